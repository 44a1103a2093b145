#include "tla_core/common/data_directory.h"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace tla {

std::string data_directory_for(const std::string& library, const std::string& package,
                               const std::string& relative, const std::string& source_directory) {
  const std::filesystem::path lib = std::filesystem::path(library).parent_path();
  if (lib.filename() != "lib") return source_directory;
  const std::filesystem::path installed = lib.parent_path() / "share" / package / relative;
  std::error_code error;
  return std::filesystem::is_directory(installed, error) ? installed.string() : source_directory;
}

std::string data_directory(const std::string& package, const std::string& relative,
                           const std::string& source_directory) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&data_directory_for), &info) == 0 || info.dli_fname == nullptr) {
    return source_directory;
  }
  std::error_code error;
  const std::filesystem::path library = std::filesystem::canonical(info.dli_fname, error);
  if (error) return source_directory;
  return data_directory_for(library.string(), package, relative, source_directory);
}

}  // namespace tla
