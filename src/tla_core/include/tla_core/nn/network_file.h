// The network file format of a run's weights (weights/<agent>.bin, checkpoints/step_<N>/): a
// "TLAW1" header line with the layer sizes, the output activation and its scale, then the
// float32 parameters in the PolicyWeights layout.
#pragma once

#include <string>

#include "tla_core/nn/mlp.h"

namespace tla {

// Writes through a temporary file and a rename, so a reader never sees half a file. Throws
// InvalidInput if the file cannot be written.
void save_network(const Mlp& network, const std::string& path);
// Throws InvalidInput naming the file if it cannot be read, is not a TLAW1 file or is truncated.
Mlp load_network(const std::string& path);

}  // namespace tla
