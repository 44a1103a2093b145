// graph_manager: the graph in one process (train.launch nodelet:=true). Loads the nodes named in
// its ~nodelets parameter (sim, slow_policy, ...: tla_ros/SimNodelet, ...) into itself as
// nodelets, so that their messages pass as shared pointers, and unloads them when roscpp shuts
// down (the end of the run, Ctrl-C, roslaunch's end). A nodelet's private parameters are under
// its name in the manager's namespace (/tla/learner/weights_dir). Unlike nodelet's own manager
// there is no loader process per node: at the end of a launch each loader would wait for its
// manager's unload service while the manager itself was going.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <cctype>
#include <string>
#include <vector>

namespace {

// "slow_policy" -> "tla_ros/SlowPolicyNodelet"
std::string nodelet_type(const std::string& name) {
  std::string type = "tla_ros/";
  bool upper = true;
  for (const char c : name) {
    if (c == '_') {
      upper = true;
      continue;
    }
    type += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return type + "Nodelet";
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "manager");
  ros::NodeHandle private_nh("~");
  std::vector<std::string> names;
  if (!private_nh.getParam("nodelets", names) || names.empty()) {
    ROS_FATAL("graph_manager: ~nodelets: expected a list of the graph's nodes, e.g. [learner, sim, slow_policy, "
              "fast_policy, switch]");
    return 1;
  }
  int status = 0;
  {
    nodelet::Loader loader(false);  // no load/unload services: the graph is this list
    for (const std::string& name : names) {
      const std::string type = nodelet_type(name);
      if (!loader.load(ros::names::resolve(name), type, {}, {})) {
        ROS_FATAL("graph_manager: ~nodelets: cannot load '%s' (%s); expected sim, slow_policy, fast_policy, switch, "
                  "learner or recorder",
                  name.c_str(), type.c_str());
        status = 1;
        ros::shutdown();
        break;
      }
    }
    ros::spin();
    loader.clear();  // every node goes while roscpp is still there for its publishers' teardown
  }
  return status;
}
