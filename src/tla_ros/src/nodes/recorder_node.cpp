// recorder: writes the episode topics (observation, slow/fast/executed actions, gate, episode
// statistics) into <run_dir>/episodes.bag. The bag is closed after the run's final evaluation,
// or when the node stops.
#include <rosbag/bag.h>
#include <tla_msgs/Action.h>
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/GateState.h>
#include <tla_msgs/Observation.h>

#include <filesystem>
#include <vector>

#include "tla_core/common/error.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/queues.h"

namespace tla_ros {

class RecorderNode {
 public:
  RecorderNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)), health_(nh, "recorder"), evaluations_(config_.train.eval_episodes, config_.train.return_range()) {
    if (config_.run_dir.empty()) throw tla::InvalidInput("run_dir: expected a directory for the bag");
    std::filesystem::create_directories(config_.run_dir);
    std::string bag_name;
    private_nh.param<std::string>("bag_name", bag_name, "episodes.bag");  // evaluate.launch: evaluation.bag
    path_ = config_.run_dir + "/" + bag_name;
    bag_.open(path_, rosbag::bagmode::Write);
    record<tla_msgs::Observation>(nh, "observation", Owner::kSim);
    record<tla_msgs::Action>(nh, "slow/action", Owner::kSlowPolicy);
    record<tla_msgs::Action>(nh, "fast/action", Owner::kFastPolicy);
    record<tla_msgs::Action>(nh, "action", Owner::kSwitch);
    record<tla_msgs::GateState>(nh, "gate", Owner::kSwitch);
    record<tla_msgs::EpisodeStats>(nh, "episode", Owner::kSim);
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("recorder: writing %s", path_.c_str());
  }
  ~RecorderNode() { close(); }

  void close() {
    if (!bag_.isOpen()) return;
    bag_.close();
    // Not INFO: it said where the bag goes at the start, and the run's final table stays the
    // last thing it prints (in another process, the learner may print it first).
    ROS_DEBUG("recorder: closed %s", path_.c_str());
  }

 private:
  // The bag holds the graph's own messages: a topic's owner's only (tla_ros/topic_owners.h).
  template <typename Msg>
  void record(ros::NodeHandle& nh, const std::string& topic, Owner owner) {
    const std::string resolved = nh.resolveName(topic);
    using Event = ros::MessageEvent<const Msg>;
    const boost::function<void(const Event&)> callback = [this, resolved, owner](const Event& event) {
      if (!health_.from_owner(event, owner, resolved.c_str()) || !bag_.isOpen()) return;
      bag_.write(resolved, ros::Time::now(), *event.getMessage());
      on_message(*event.getMessage());
    };
    subscribers_.push_back(nh.subscribe<Msg>(topic, kPerStepQueue, callback));  // a bag keeps every message
  }

  template <typename Msg>
  void on_message(const Msg&) {}
  void on_message(const tla_msgs::EpisodeStats& msg) {
    if (evaluations_.add(from_msg(msg)) && tla::ends_run(evaluations_.result().total_steps, config_.train.steps)) close();
  }

  NodeConfig config_;
  NodeHealth health_;
  tla::EvaluationCollector evaluations_;
  std::string path_;
  rosbag::Bag bag_;
  std::vector<ros::Subscriber> subscribers_;
  ReadyAnnouncement ready_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(RecorderNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::RecorderNode>(argc, argv, "recorder"); }
#endif
