<?xml version="1.0"?>
<package format="2">
  <name>tla_ros</name>
  <version>0.1.0</version>
  <description>ROS nodes, launch files and configs of the temporally layered RL stack.</description>
  <maintainer email="maintainers@tla-stack.org">TLA stack maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tla_msgs</depend>
  <depend>tla_core</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
