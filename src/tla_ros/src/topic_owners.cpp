#include "tla_ros/topic_owners.h"

#include <algorithm>

#include "tla_core/common/error.h"

namespace tla_ros {

const char* role_name(Owner owner) {
  switch (owner) {
    case Owner::kSim:
      return "sim";
    case Owner::kSlowPolicy:
      return "slow_policy";
    case Owner::kFastPolicy:
      return "fast_policy";
    case Owner::kSwitch:
      return "switch";
    case Owner::kLearner:
      return "learner";
  }
  return "?";
}

TopicOwners::TopicOwners(const ros::NodeHandle& group) {
  for (const Owner owner : kOwners) {
    const std::string key = std::string("publishers/") + role_name(owner);
    std::vector<std::string> names;
    std::string name;
    if (group.getParam(key, names)) {
      if (names.empty()) throw tla::InvalidInput(group.resolveName(key) + ": expected a name or a non-empty list of names");
    } else if (group.getParam(key, name)) {
      names.push_back(name);
    } else if (group.hasParam(key)) {
      throw tla::InvalidInput(group.resolveName(key) + ": expected a node name or a list of node names");
    } else {
      names.push_back(role_name(owner));
    }
    auto& callers = callers_[static_cast<std::size_t>(owner)];
    for (const std::string& n : names) callers.push_back(group.resolveName(n));
  }
}

bool TopicOwners::owns(Owner owner, const std::string& caller_id) const {
  const auto& callers = callers_[static_cast<std::size_t>(owner)];
  return std::find(callers.begin(), callers.end(), caller_id) != callers.end();
}

std::string TopicOwners::describe(Owner owner) const {
  std::string text;
  for (const std::string& c : callers_[static_cast<std::size_t>(owner)]) text += (text.empty() ? "" : " or ") + c;
  return text;
}

}  // namespace tla_ros
