// How many threads the BLAS behind the networks may use. The networks are small (400-300 at
// batch 256): a second BLAS thread costs more than it gains, and idle OpenBLAS threads spin,
// taking CPU from the other nodes of the graph. Parallelism comes from running independent
// updates side by side instead.
#pragma once

namespace tla {

// Uses one BLAS thread unless the user set OPENBLAS_NUM_THREADS, which then wins.
void use_default_blas_threads();

}  // namespace tla
