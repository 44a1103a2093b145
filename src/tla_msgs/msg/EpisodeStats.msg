# Statistics of one finished episode, published by the sim on /tla/episode.
uint64 episode
bool evaluation
uint64 total_steps      # training steps taken when the episode ended
float64 episode_return
uint32 length
uint32 decisions        # steps at which a policy chose an action (the rest repeated one)
uint32 slow_steps       # windows started: TLA's slow policy and gate acted (also when the gate opened); TempoRL's repetitions
uint32 fast_steps       # steps whose action the fast policy chose
float64 action_repetition  # percent of steps whose action equals the previous one (per dim, averaged)
float64 jerk               # mean abs action change per step (per dim, averaged)
uint64 macs
bool terminal
bool truncated
uint32 generation       # the observation's (Observation.generation)
uint32 deadline_misses # async mode: steps whose action missed its deadline (the sim held the last one)
