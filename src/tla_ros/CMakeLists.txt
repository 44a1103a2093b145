cmake_minimum_required(VERSION 3.10)
project(tla_ros)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS roscpp rosbag rosgraph_msgs tla_msgs tla_core)
catkin_package(CATKIN_DEPENDS roscpp rosbag rosgraph_msgs tla_msgs tla_core)

add_library(tla_ros_common src/conversions.cpp src/node_config.cpp src/weights_cache.cpp)
target_include_directories(tla_ros_common PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(tla_ros_common PUBLIC ${catkin_LIBRARIES})
add_dependencies(tla_ros_common ${catkin_EXPORTED_TARGETS})

foreach(node sim slow_policy fast_policy switch learner recorder)
  add_executable(${node} src/nodes/${node}_node.cpp)
  target_link_libraries(${node} tla_ros_common)
  install(TARGETS ${node} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(conversions_test test/conversions_test.cpp)
  target_link_libraries(conversions_test tla_ros_common gtest_main)
  add_rostest(test/graph.test)
  add_rostest(test/graph_equals_trainer.test)
  add_rostest(test/bad_input.test)
  add_rostest(test/bad_launch.test)
endif()
