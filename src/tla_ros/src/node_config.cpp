#include "tla_ros/node_config.h"

#include <std_msgs/String.h>

#include "tla_core/envs/registry.h"
#include "tla_core/run/components.h"
#include "tla_ros/queues.h"

namespace tla_ros {

NodeConfig load_node_config(const ros::NodeHandle& nh) {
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
    return std::nullopt;
  };
  tla::RunArguments arguments{argument("env"), argument("algo"), argument("seed"), argument("steps"),
                              tla::split_overrides(overrides)};
  // An unknown env is reported as such, not as a missing <env>.yaml.
  if (arguments.env) tla::make_env(*arguments.env);
  NodeConfig config;
  config.train = tla::resolve_run_config(file, arguments);
  const tla::EnvShape env = tla::env_shape(config.train);
  config.state_dim = env.state_dim;
  config.action_dim = env.action_dim;
  nh.param<std::string>("run_dir", config.run_dir, "");
  return config;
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
