#include "tla_core/common/flush_denormals.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace tla {
namespace {

#if defined(__SSE__)
constexpr unsigned kFlushToZero = 0x8000;      // results that would be denormal become zero
constexpr unsigned kDenormalsAreZero = 0x0040;  // denormal inputs are read as zero
#endif

}  // namespace

FlushDenormals::FlushDenormals() {
#if defined(__SSE__)
  previous_ = _mm_getcsr();
  _mm_setcsr(previous_ | kFlushToZero | kDenormalsAreZero);
#endif
}

FlushDenormals::~FlushDenormals() {
#if defined(__SSE__)
  _mm_setcsr(previous_);
#endif
}

}  // namespace tla
