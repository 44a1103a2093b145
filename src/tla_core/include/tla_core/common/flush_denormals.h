// Flushes denormal floats to zero on the calling thread while in scope (x86's FTZ and DAZ
// flags), restoring the previous mode after. Training drives Adam's second moments and some
// gradients into the denormal range, where every operation on them takes a microcode assist, and
// Adam's update grows from a small share of a training step to a large one (docs/benchmarks.md,
// design decisions). Elsewhere than x86 it does nothing.
#pragma once

namespace tla {

class FlushDenormals {
 public:
  FlushDenormals();
  ~FlushDenormals();
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned previous_ = 0;
};

}  // namespace tla
