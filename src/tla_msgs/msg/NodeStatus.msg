# What one node of the graph refused and how it waited, on /tla/node_status once a second.
string node
uint32 generation
uint64 foreign          # messages from a publisher that does not own their topic (ignored)
uint64 malformed        # messages rejected for their content
uint64 duplicates       # repeated or stale messages from a topic's owner (ignored)
uint64 stalls           # waits longer than stall_timeout (each logged as a WARN)
uint64 resent           # answers sent again for a repeated input
