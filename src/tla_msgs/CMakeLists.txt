cmake_minimum_required(VERSION 3.10)
project(tla_msgs)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs)
add_message_files(FILES
  Observation.msg Action.msg GateState.msg Transition.msg
  PolicyWeights.msg EpisodeStats.msg LearnerStatus.msg SimState.msg NodeStatus.msg DeployStatus.msg)
generate_messages(DEPENDENCIES std_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs)
