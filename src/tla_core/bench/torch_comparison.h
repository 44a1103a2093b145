// PyTorch's time for the same TD3 update and TLA step as ours (bench/torch_reference.py, which
// needs python3-torch), timed in alternation with ours on one thread and on two, and the ratios.
#pragma once

#include <vector>

#include "learner_workload.h"

namespace bench {

// Prints the comparison for these shapes, or one line saying why it was skipped.
void compare_with_torch(const std::vector<Shape>& shapes);

}  // namespace bench
