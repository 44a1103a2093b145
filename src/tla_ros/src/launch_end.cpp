#include "tla_ros/launch_end.h"

#include <ros/ros.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace tla_ros {

namespace {

// Whether the process's command line runs roslaunch: its program ("roslaunch"), or the program
// its interpreter runs ("python3 /usr/bin/roslaunch ...").
bool runs_roslaunch(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t start = 0;
  for (int arg = 0; arg < 2 && start < cmdline.size(); ++arg) {
    const std::size_t end = cmdline.find('\0', start);
    const std::string word = cmdline.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (std::filesystem::path(word).filename() == "roslaunch") return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

}  // namespace

bool interrupt_parent_roslaunch() {
  const pid_t parent = getppid();
  if (parent <= 1 || !runs_roslaunch(parent)) return false;
  return kill(parent, SIGINT) == 0;
}

void end_launch() {
  if (!interrupt_parent_roslaunch()) ros::shutdown();
}

}  // namespace tla_ros
