// Where the project's code finds its data files (the MJCF models, the env configs): in the install
// space its library was installed to, or else in the source tree the build was configured from.
// So an install space reads its own copies, and a devel space (or a campaign's snapshot of the
// binaries) reads the sources. Found from the library, not the executable, so that any host of it
// (a node of another package, a nodelet manager, python through ctypes) finds the same files.
#pragma once

#include <string>

namespace tla {

// <prefix>/share/<package>/<relative> when library is <prefix>/lib/<name> and that directory
// exists (catkin's install layout); source_directory otherwise.
std::string data_directory_for(const std::string& library, const std::string& package,
                               const std::string& relative, const std::string& source_directory);

// data_directory_for the file that holds tla_core's code in this process (libtla_core.so).
std::string data_directory(const std::string& package, const std::string& relative,
                           const std::string& source_directory);

}  // namespace tla
