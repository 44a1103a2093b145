# Sourced by the scripts: a ROS environment that works on Debian 12's ROS packages (README, "The two
# commands").
# The image may put a pyenv python first on PATH, which breaks catkin and rospy.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
# One machine by default; a user who set ROS_IP (docs/multi-machine.md) keeps it.
if [ -z "${ROS_IP:-}" ]; then export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"; fi
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
workspace_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export workspace_root
