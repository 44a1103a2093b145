# The parameters of one network, on /tla/weights/<agent> (slow, fast, gate). The topic hands each
# new subscriber the latest message, as a latched one would.
string agent
uint64 version          # learner updates done when these weights were taken
uint64 valid_through    # they stay the weights through this version (>= version): the learner
                        # sends a network again only once an update may have changed it
uint32[] layer_sizes    # e.g. [3, 400, 300, 1]
string output           # "tanh" (scaled by output_scale) or "linear"
float32 output_scale
float32[] parameters    # per layer: weights (out x in, column-major) then biases
uint32 generation       # the learner's (Observation.generation): weights of a newer generation
                        # replace any version held, those of an older one are ignored
