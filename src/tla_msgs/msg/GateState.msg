# The switch's gate for one env step, on /tla/gate.
uint64 episode
uint32 step
bool fast_active       # the fast policy acts at this step (TempoRL: it chooses the action to repeat)
bool window_start      # this step starts a window (the gate is evaluated here)
float32[] q_values     # gate Q-values [keep slow, open fast] at the window start (TempoRL: empty,
                       # the repeat is chosen after this message, see /tla/action repeat)
bool explored          # the gate choice was random (warm-up or epsilon)
uint32 decisions       # running counts for the episode before this step
uint32 slow_steps
uint32 fast_steps
uint64 policy_version
