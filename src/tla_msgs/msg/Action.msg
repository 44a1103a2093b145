# An action for one env step: /tla/slow/action, /tla/fast/action and the executed /tla/action.
uint8 SOURCE_SLOW=0
uint8 SOURCE_FAST=1
uint64 episode
uint32 step
float32[] action
uint8 source
uint64 policy_version  # version of the weights that produced it
bool window_start      # /tla/action: a window starts here (the slow policy or, for TempoRL, the
                       # action policy, and the gate ran at this step)
bool decision          # /tla/action: choosing it took a new decision
uint32 repeat          # /tla/action: steps this decision holds the action (τ for a slow window,
                       # 1 for a fast step, TempoRL's chosen repetition; 0 if no decision here)
uint64 macs            # /tla/action: multiply-accumulates spent choosing it (slow, gate, fast passes)
