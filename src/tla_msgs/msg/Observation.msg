# One observation of the environment, published by the sim on /tla/observation.
# The sim publishes one after every reset and after every env step; the post-step
# observation of step t is also the one the policies act on at step t+1.
uint8 MODE_WARMUP=0    # before start_steps: the policies act uniformly at random
uint8 MODE_EXPLORE=1   # policies with exploration noise, epsilon-greedy gate
uint8 MODE_EVAL=2      # deterministic policies, greedy gate; nothing is learned
uint64 episode         # unique over the run (training and evaluation episodes share the counter)
uint32 step            # env steps taken in this episode before this observation
float32[] state
float64 reward         # reward of the step that led here (0 after a reset)
bool terminal          # the episode ended in a terminal state (do not bootstrap)
bool truncated         # the episode ended at its time limit (bootstrap)
int32 decisions_left   # decision budget left in this episode, -1 if unbounded
uint8 mode
bool act               # the policies act on this observation (false when the episode ended
                       # or while the sim runs an evaluation before continuing from here)
uint64 total_steps     # training env steps taken in the run so far
uint64 weights_version # sync mode: policies act only with weights current at this version
uint32 generation      # times the run has gone back to a checkpoint (a node restarted); a node
                       # drops what it holds of an older generation and ignores its messages
float32[] held_action  # async mode: the action the sim applied at the step that led here because the
                       # switch's action missed the step's deadline (empty: the switch's was applied)
