<?xml version="1.0"?>
<package format="2">
  <name>tla_core</name>
  <version>0.1.0</version>
  <description>ROS-free core of the temporally layered RL stack: environments, networks, agents, metrics, trainer.</description>
  <maintainer email="maintainers@tla-stack.org">TLA stack maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libmujoco-dev</depend>
  <depend>libbox2d-dev</depend>
  <depend>openssl</depend>
  <depend>libdnnl-dev</depend>
  <test_depend>gtest</test_depend>
</package>
