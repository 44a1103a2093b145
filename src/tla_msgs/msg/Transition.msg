# One env step as the learner sees it, published by the switch on /tla/transition.
uint64 episode
uint32 step
uint64 total_step      # index of this training step in the run (0-based)
float32[] state
float32[] slow_action  # the slow action held at this step (anchors the consistency penalty)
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
