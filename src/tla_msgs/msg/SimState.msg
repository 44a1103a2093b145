# The sim's part of a checkpoint, and the checkpoint a run goes on from.
# /tla/sim/checkpoint (sim to learner): at each checkpoint, the state SimDriver saved.
# /tla/sim/resume (learner to sim, latched): the checkpoint to go back to, in a new generation;
# an empty state starts the run from its beginning.
uint32 generation
uint64 total_steps      # the checkpoint's training step
uint64 episodes         # episode summaries the sim had published before it
uint8[] state
