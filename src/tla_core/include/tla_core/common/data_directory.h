// Where an executable finds the project's data files (the MJCF models, the env configs): in the
// install space it was installed to, or else in the source tree the build was configured from.
// So an install space works without its source tree, and a devel space reads the sources.
#pragma once

#include <string>

namespace tla {

// <prefix>/share/<package>/<relative> when executable is <prefix>/lib/<a package>/<name> and that
// directory exists (catkin's install layout); source_directory otherwise.
std::string data_directory_for(const std::string& executable, const std::string& package,
                               const std::string& relative, const std::string& source_directory);

// data_directory_for this process's executable (/proc/self/exe).
std::string data_directory(const std::string& package, const std::string& relative,
                           const std::string& source_directory);

}  // namespace tla
