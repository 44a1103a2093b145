#include "tla_ros/render/video_writer.h"

#include <sys/wait.h>

#include <cmath>

#include "tla_core/common/error.h"

namespace tla_ros {

namespace {

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// The path as one shell word.
std::string quoted(const std::string& path) {
  std::string out = "'";
  for (const char c : path) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), frame_bytes_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw tla::InvalidInput("size: expected an even width and height, got " + std::to_string(width) + "x" +
                            std::to_string(height));
  }
  if (!std::isfinite(fps) || fps <= 0) throw tla::InvalidInput("fps: expected frames per second > 0");
  std::string encode;
  if (ends_with(path, ".mp4")) {
    encode = "-c:v libx264 -pix_fmt yuv420p -crf 23 -movflags +faststart";
  } else if (ends_with(path, ".gif")) {
    encode = "-vf \"split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse\" -loop 0";
  } else if (ends_with(path, ".png")) {
    encode = "-frames:v 1 -update 1";
    still_ = true;
  } else {
    throw tla::InvalidInput("out: expected a .mp4, .gif or .png file, got " + path);
  }
  const std::string command = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width) + "x" +
                              std::to_string(height) + " -r " + std::to_string(fps) + " -i - " + encode + " " +
                              quoted(path);
  pipe_ = popen(command.c_str(), "w");
  if (!pipe_) throw tla::InvalidInput("render: cannot start ffmpeg (install Debian's ffmpeg package)");
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void VideoWriter::write(const std::vector<unsigned char>& rgb) {
  if (!pipe_) throw tla::InvalidInput("render: the video " + path_ + " is closed");
  if (rgb.size() != frame_bytes_) throw tla::InvalidInput("frame: expected " + std::to_string(frame_bytes_) + " bytes");
  if (still_ && frames_ > 0) return;  // a still takes the first frame
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    throw tla::InvalidInput("render: ffmpeg stopped taking frames for " + path_);
  }
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw tla::InvalidInput("render: ffmpeg failed to write " + path_);
  }
}

}  // namespace tla_ros
