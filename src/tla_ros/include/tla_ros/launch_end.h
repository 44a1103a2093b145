// How a finished run ends the launch that started it. roslaunch has no request to end a launch:
// a required process that exits ends it, but with an error banner, and then every nodelet
// loader process waits for its manager's unload service while the manager is going. So the
// node that sees the run complete interrupts its roslaunch as Ctrl-C does (SIGINT), and
// roslaunch stops the graph's processes as at any normal end.
#pragma once

namespace tla_ros {

// Sends SIGINT to the roslaunch that started this process and returns true; returns false,
// sending nothing, when the parent process is not roslaunch (rostest, rosrun, a shell): the
// caller then ends its own process.
bool interrupt_parent_roslaunch();

// The run is complete: interrupts the roslaunch that started this process, or else shuts this
// process's roscpp down (under rostest a required node then ends the test's launch).
void end_launch();

}  // namespace tla_ros
