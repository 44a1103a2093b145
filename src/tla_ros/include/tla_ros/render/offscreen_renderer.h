// Draws a MuJoCo task's state into an RGB image with no display: a software OpenGL context
// (OSMesa), MuJoCo's renderer on its offscreen buffer, a camera tracking the robot's root body,
// distance marks on a floor plane (so that forward motion shows against the tracking camera), and an
// overlay of what the controller did: text in the top corners and a strip along the bottom with
// one cell per step of the episode, coloured by the layer that acted.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace tla_ros {

class OffscreenRenderer {
 public:
  struct Cell {
    std::array<float, 3> rgb;
  };
  struct Overlay {
    std::string top_left;   // lines separated by '\n'
    std::string top_right;
    std::vector<Cell> timeline;  // the steps so far
    int timeline_length = 0;     // cells the full strip has (the episode's steps)
  };

  // Copies the model (the offscreen buffer is sized to width x height). Throws
  // tla::InvalidInput when no OpenGL context can be made.
  OffscreenRenderer(const mjModel_* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The frame of data's state: width x height x 3 bytes, the top row first.
  const std::vector<unsigned char>& render(const mjData_* data, const Overlay& overlay);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Gl;  // the OSMesa context and MuJoCo's visualisation structures
  int width_;
  int height_;
  bool has_floor_ = false;  // the distance marks go on a floor plane only
  std::unique_ptr<Gl> gl_;
  std::vector<unsigned char> bottom_up_;
  std::vector<unsigned char> frame_;
};

}  // namespace tla_ros
