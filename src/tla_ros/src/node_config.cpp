#include "tla_ros/node_config.h"

#include <std_msgs/String.h>

#include <sstream>

#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"
#include "tla_core/run/components.h"
#include "tla_ros/queues.h"

namespace tla_ros {

namespace {

// An actor group joining a learner (join.launch): the learner's resolved config, once it is up.
tla::TrainConfig joined_config(const ros::NodeHandle& nh, const std::string& source) {
  int group = 0;
  if (!nh.getParam("actor_group", group)) {
    std::string text;
    if (!nh.getParam("actor_group", text)) throw tla::InvalidInput(nh.resolveName("actor_group") + ": expected the group's index");
    group = std::stoi(text);
  }
  std::string yaml;
  while (!nh.getParam(source, yaml)) {
    if (!ros::ok()) throw tla::InvalidInput(source + ": the learner's config never came");
    ROS_INFO_THROTTLE(5.0, "waiting for the learner's config at %s", nh.resolveName(source).c_str());
    ros::WallDuration(0.2).sleep();
  }
  return tla::group_config(yaml, group);
}

}  // namespace

NodeConfig load_node_config(const ros::NodeHandle& nh) {
  NodeConfig config;
  std::string source;
  if (nh.getParam("config_from", source) && !source.empty()) {
    config.train = joined_config(nh, source);
  } else {
    config.train = resolved_config(nh);
  }
  const tla::EnvShape env = tla::env_shape(config.train);
  config.state_dim = env.state_dim;
  config.action_dim = env.action_dim;
  nh.param<std::string>("run_dir", config.run_dir, "");
  return config;
}

tla::TrainConfig resolved_config(const ros::NodeHandle& nh) {
  std::string file;
  std::string overrides;
  nh.param<std::string>("config_file", file, "");
  nh.param<std::string>("config_overrides", overrides, "");
  // Launch arguments (env, algo, seed, steps): text, or a number the launch file did not quote.
  const auto argument = [&nh](const char* key) -> std::optional<std::string> {
    std::string value;
    if (nh.getParam(key, value) && !value.empty()) return value;
    int number = 0;
    if (nh.getParam(key, number)) return std::to_string(number);
    double real = 0.0;
    if (nh.getParam(key, real)) {
      std::ostringstream text;
      text.precision(17);
      text << real;
      return text.str();
    }
    return std::nullopt;
  };
  tla::RunArguments arguments{argument("env"), argument("algo"), argument("seed"), argument("steps"),
                              tla::split_overrides(overrides)};
  // The asynchronous mode's launch arguments are config keys, set after the overrides.
  const std::optional<std::string> mode = argument("mode");
  if (mode && *mode != "sync" && *mode != "async") {
    throw tla::InvalidInput(nh.resolveName("mode") + ": expected sync or async, got '" + *mode + "'");
  }
  if (mode == std::optional<std::string>("async")) arguments.overrides.push_back("sync=false");
  for (const char* key : {"updates_per_step", "control_rate", "time_scale", "actor_groups", "actor_group"}) {
    if (const std::optional<std::string> value = argument(key)) arguments.overrides.push_back(std::string(key) + "=" + *value);
  }
  // An unknown env is reported as such, not as a missing <env>.yaml.
  if (arguments.env) tla::make_env(*arguments.env);
  return tla::resolve_run_config(file, arguments);
}

ReadyAnnouncement::ReadyAnnouncement(ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : publisher_(nh.advertise<std_msgs::String>("ready", kControlQueue, true)) {
  const std::string& ns = private_nh.getNamespace();
  std_msgs::String name;
  name.data = ns.substr(ns.find_last_of('/') + 1);
  publisher_.publish(name);
}

tla::Mlp actor_shape(const NodeConfig& config) { return tla::actor_shape(config.train); }

tla::Mlp gate_shape(const NodeConfig& config) { return tla::gate_shape(config.train); }

}  // namespace tla_ros
