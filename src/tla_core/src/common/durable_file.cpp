#include "tla_core/common/durable_file.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tla_core/common/error.h"

namespace tla {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw InvalidInput(what + " '" + path + "': " + std::strerror(errno));
}

// An open descriptor, closed on every path out.
class Descriptor {
 public:
  Descriptor(const std::string& path, int flags) : fd_(::open(path.c_str(), flags | O_CLOEXEC, 0644)) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  // Closes now, reporting the error a deferred write may only show here.
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

void sync_directory_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  Descriptor dir(parent.empty() ? std::string(".") : parent.string(), O_RDONLY | O_DIRECTORY);
  // Some filesystems refuse to sync a directory; the rename itself is still atomic there.
  if (dir.get() >= 0) ::fsync(dir.get());
}

}  // namespace

void write_file_durably(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp";
  {
    Descriptor out(tmp, O_WRONLY | O_CREAT | O_TRUNC);
    if (out.get() < 0) fail("cannot create", tmp);
    std::size_t written = 0;
    while (written < bytes.size()) {
      const ssize_t n = ::write(out.get(), bytes.data() + written, bytes.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail("cannot write", tmp);
      written += static_cast<std::size_t>(n);
    }
    if (::fsync(out.get()) != 0) fail("cannot flush", tmp);
    if (!out.close()) fail("cannot close", tmp);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename into", path);
  sync_directory_of(path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("cannot read '" + path + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InvalidInput("failed reading '" + path + "'");
  return std::move(bytes).str();
}

void sync_file(const std::string& path) {
  Descriptor file(path, O_RDONLY);
  if (file.get() < 0) fail("cannot open", path);
  if (::fsync(file.get()) != 0) fail("cannot flush", path);
}

std::uint32_t crc32_of(std::string_view bytes) {
  return static_cast<std::uint32_t>(
      ::crc32_z(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<z_size_t>(bytes.size())));
}

}  // namespace tla
