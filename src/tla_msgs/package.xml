<?xml version="1.0"?>
<package format="2">
  <name>tla_msgs</name>
  <version>0.1.0</version>
  <description>Messages of the temporally layered RL stack.</description>
  <maintainer email="maintainers@tla-stack.org">TLA stack maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
