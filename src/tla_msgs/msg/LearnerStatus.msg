# Learner progress, on /tla/learner/status.
uint64 transitions      # training transitions consumed
uint64 updates          # learner steps with gradient updates
uint64 rejected         # malformed transitions rejected
uint64 slow_buffer
uint64 fast_buffer
uint64 gate_buffer
float32 slow_critic_loss
float32 slow_actor_loss
float32 fast_critic_loss
float32 fast_actor_loss
float32 gate_loss
float64 updates_per_second
uint64 slow_version
uint64 fast_version
uint64 gate_version
int64 policy_lag        # learner version minus the version that produced the last transition (async: the largest so far)
uint64 checkpoint_step  # training step of the newest checkpoint written (0: none yet)
uint32 generation
bool run_complete       # the final evaluation is recorded and the run's files are written
# The asynchronous mode's (mode:=async; all zero in sync mode):
bool asynchronous    # the asynchronous mode (sync=false)
float64 update_to_data  # updates per transition stored from start_steps on (the cap: updates_per_step)
float64 policy_lag_mean # over the transitions stored: learner version at insert minus behaviour version
uint64 policy_lag_max
string policy_lag_histogram # the histogram: "mean 2.3, max 9 (0: 120, 1: 40, 2-3: 31, ...)"
uint64 dropped          # transitions lost on the way (a gap in a group's steps) and the rest of their episode (expected: 0)
uint64 deadline_misses  # training and evaluation steps whose action missed its deadline, over all actors
