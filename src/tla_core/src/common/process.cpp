#include "tla_core/common/process.h"

#include <malloc.h>

#include <cstdlib>

extern "C" void openblas_set_num_threads(int num_threads);

namespace tla {

void configure_process() {
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) openblas_set_num_threads(1);
  // Serve large blocks from the heap (not fresh mmaps) and never trim it back to the OS.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

}  // namespace tla
