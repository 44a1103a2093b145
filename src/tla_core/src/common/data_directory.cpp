#include "tla_core/common/data_directory.h"

#include <filesystem>
#include <system_error>

namespace tla {

std::string data_directory_for(const std::string& executable, const std::string& package,
                               const std::string& relative, const std::string& source_directory) {
  const std::filesystem::path lib = std::filesystem::path(executable).parent_path().parent_path();
  if (lib.filename() != "lib") return source_directory;
  const std::filesystem::path installed = lib.parent_path() / "share" / package / relative;
  std::error_code error;
  return std::filesystem::is_directory(installed, error) ? installed.string() : source_directory;
}

std::string data_directory(const std::string& package, const std::string& relative,
                           const std::string& source_directory) {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return source_directory;
  return data_directory_for(executable.string(), package, relative, source_directory);
}

}  // namespace tla
