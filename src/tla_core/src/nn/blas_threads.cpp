#include "tla_core/nn/blas_threads.h"

#include <cstdlib>

extern "C" void openblas_set_num_threads(int num_threads);

namespace tla {

void use_default_blas_threads() {
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) openblas_set_num_threads(1);
}

}  // namespace tla
