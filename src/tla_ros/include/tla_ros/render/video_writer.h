// Encodes RGB frames with Debian's ffmpeg, through a pipe: an MP4 (H.264), a GIF (with its own
// palette), or, for a .png path, the first frame as a still. The format is the path's extension.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tla_ros {

class VideoWriter {
 public:
  // Throws tla::InvalidInput for another extension, a bad size or rate, or no ffmpeg.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // closes, ignoring ffmpeg's status (call close() to hear it)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame of width x height x 3 bytes, the top row first.
  void write(const std::vector<unsigned char>& rgb);
  // Waits for ffmpeg; throws tla::InvalidInput if it failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::string path_;
  std::size_t frame_bytes_;
  std::FILE* pipe_ = nullptr;
  int frames_ = 0;
  bool still_ = false;
};

}  // namespace tla_ros
