# Sourced by the scripts: a ROS environment that works on this Debian (see docs/platform notes).
# The image may put a pyenv python first on PATH, which breaks catkin and rospy.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
workspace_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export workspace_root
