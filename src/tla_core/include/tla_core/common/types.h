// Vector and matrix types shared by the core (float32 for networks, as on the wire).
#pragma once

#include <Eigen/Core>

namespace tla {

using Vector = Eigen::VectorXf;
using Matrix = Eigen::MatrixXf;  // column-major; a batch is one sample per column

}  // namespace tla
