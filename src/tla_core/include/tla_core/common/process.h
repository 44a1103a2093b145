// Process-wide settings the computation relies on; every program of the stack calls
// configure_process() first.
//  - One BLAS thread (unless OPENBLAS_NUM_THREADS is set): the networks are small (400-300 at
//    batch 256), a second BLAS thread costs more than it gains, and idle OpenBLAS threads spin,
//    taking CPU from the other nodes of the graph.
//  - A heap that keeps freed memory: each update frees and reallocates its temporaries; when
//    glibc returned them to the OS, every update page-faulted and zeroed fresh pages, which took
//    about half of a TLA step (docs/benchmarks.md, design decisions).
#pragma once

namespace tla {

void configure_process();

}  // namespace tla
