# The parameters of one network, latched on /tla/weights/<agent> (slow, fast, gate).
string agent
uint64 version          # learner updates done when these weights were taken
uint32[] layer_sizes    # e.g. [3, 400, 300, 1]
string output           # "tanh" (scaled by output_scale) or "linear"
float32 output_scale
float32[] parameters    # per layer: weights (out x in, column-major) then biases
