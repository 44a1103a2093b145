// Queue sizes of the graph's topics.
#pragma once

#include <cstdint>

namespace tla_ros {

// Topics with a message per step (actions, gate states, observations, transitions, episodes).
// A subscriber in another process that falls behind (rostopic echo, rosbag record, a test in
// Python) is sent every message, late: a queue of 100 drops all but the newest once it is that
// far behind, as in the warm-up's burst of steps (graph_test on a slower machine lost up to 18
// of an episode's 200 gate states with it). In sync mode the graph's own subscribers never fall
// behind, so only a slow listener costs memory.
constexpr std::uint32_t kPerStepQueue = 10000;

}  // namespace tla_ros
