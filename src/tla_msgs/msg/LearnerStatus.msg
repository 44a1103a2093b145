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
int64 policy_lag        # learner version minus the version that produced the last transition
uint64 checkpoint_step  # training step of the newest checkpoint written (0: none yet)
uint32 generation
bool run_complete       # the final evaluation is recorded and the run's files are written
