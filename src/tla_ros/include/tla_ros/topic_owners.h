// Which node may publish each per-step topic of an actor group: the sim owns the observations,
// the episodes and the sim's checkpoint part, each policy its actions, the switch the gate, the
// executed actions and the transitions, the learner the weights and the resume point. A node
// accepts a message only when its publisher's caller id (from the connection header) is the
// owner's. The owners' caller ids come from the group's `publishers` parameter: one name or a
// list per role, relative to the group's namespace (nodes.launch sets every role to "manager"
// when the graph runs in one nodelet manager, whose caller id all its nodelets share); a role
// without one is the node of that name in the group.
#pragma once

#include <ros/ros.h>

#include <array>
#include <string>
#include <vector>

namespace tla_ros {

enum class Owner { kSim, kSlowPolicy, kFastPolicy, kSwitch, kLearner };
constexpr std::array<Owner, 5> kOwners = {Owner::kSim, Owner::kSlowPolicy, Owner::kFastPolicy, Owner::kSwitch,
                                          Owner::kLearner};
// The role's node name: "sim", "slow_policy", "fast_policy", "switch", "learner".
const char* role_name(Owner owner);

class TopicOwners {
 public:
  TopicOwners() = default;
  // Reads <group>/publishers/<role>; throws tla::InvalidInput for a value that is neither a
  // name nor a list of names.
  explicit TopicOwners(const ros::NodeHandle& group);
  bool owns(Owner owner, const std::string& caller_id) const;
  // "/tla/switch" (or "/tla/manager or /tla/teleop" for a list), for messages.
  std::string describe(Owner owner) const;

 private:
  std::array<std::vector<std::string>, kOwners.size()> callers_;
};

}  // namespace tla_ros
