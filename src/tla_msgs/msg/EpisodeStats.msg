# Statistics of one finished episode, published by the sim on /tla/episode.
uint64 episode
bool evaluation
uint64 total_steps      # training steps taken when the episode ended
float64 episode_return
uint32 length
uint32 decisions
uint32 slow_steps
uint32 fast_steps
float64 action_repetition  # percent of steps whose action equals the previous one (per dim, averaged)
float64 jerk               # mean abs action change per step (per dim, averaged)
uint64 macs
bool terminal
bool truncated
