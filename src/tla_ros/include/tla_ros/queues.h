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

// The weights topics: a listener in another process that falls behind (graph_test, with the
// machine's cores busy elsewhere, missed slow weights versions 34-49 with a queue of 1) gets the
// last 50 networks sent, at most 75 MB for Pendulum's 1.5 MB of three networks a step.
constexpr std::uint32_t kWeightsQueue = 50;

// Subscribers. In sync mode one message of each per-step topic is in flight at a time; the
// queues are headroom for a node that was busy (a checkpoint write, a slow first update).
constexpr std::uint32_t kPerStepSubscriberQueue = 1000;  // observations, gate states, episodes
constexpr std::uint32_t kActionSubscriberQueue = 100;    // the policies' and the switch's actions
constexpr std::uint32_t kWeightsSubscriberQueue = 10;    // a policy keeps the newest network only
// The learner must see every transition and observation: a dropped one would change the run.
// (0 is roscpp's unbounded queue.)
constexpr std::uint32_t kEveryMessageQueue = 0;

// Control topics: a message per evaluation, checkpoint or status second.
constexpr std::uint32_t kControlQueue = 10;
// The ready announcements: one per node, of any number of actor groups.
constexpr std::uint32_t kReadyQueue = 100;
// A latched resume request: the newest is the only one that counts.
constexpr std::uint32_t kLatestOnlyQueue = 1;

}  // namespace tla_ros
