# One env step as the learner sees it, published by the switch on /tla/transition.
uint64 episode
uint32 step
uint64 total_step      # index of this training step in the run (0-based)
bool window_start      # a window starts at this step (for TempoRL: a repetition)
float32[] state
float32[] slow_action  # the action the window holds (TLA's slow action, anchoring the consistency
                       # penalty; TempoRL's repeated action)
float32[] fast_action  # empty when the gate is closed
bool gate
float32[] action       # the executed action
float64 reward
float32[] next_state
bool terminal
bool truncated
uint64 slow_version
uint64 fast_version
uint64 gate_version
uint32 generation      # the observation's (Observation.generation)
