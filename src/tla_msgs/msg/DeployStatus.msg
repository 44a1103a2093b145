# The deployed controller's state (deploy.launch's robot_bridge), on /tla/deploy/status once a
# second. Latencies are from a robot observation's arrival to its command's publication, in
# seconds, over the newest samples: for steps the slow layer served, and steps with the gate open.
bool enabled            # commands go out (the robot_bridge's enable service)
bool timed_out          # no observation for observation_timeout: the safe command goes out
uint64 episode          # the bridge's episode (a new one after each timeout or new_episode call)
uint64 observations     # robot observations accepted
uint64 rejected         # robot observations or actions refused (non-finite, wrong size, missing joint)
uint64 commands         # commands sent from the controller (not counting safe commands)
uint64 late_actions     # actions that came after the robot's next observation (not sent)
uint64 slow_steps       # latency samples of steps the slow layer served, in all
uint64 fast_steps       # and of steps the fast layer served
float64 slow_latency_p50
float64 slow_latency_p99
float64 fast_latency_p50
float64 fast_latency_p99
