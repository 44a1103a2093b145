#include "tla_ros/render/offscreen_renderer.h"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "tla_core/common/error.h"

namespace tla_ros {

namespace {

constexpr int kMaxGeoms = 2000;
constexpr int kStripHeight = 14;  // pixels of the timeline strip
constexpr double kMarkSpacing = 1.0;  // metres between floor marks

}  // namespace

struct OffscreenRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa draws into it (RGBA)
  mjModel* model = nullptr;
  mjData* data = nullptr;  // a copy of the caller's, which visualisation may write to
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context_mj;

  ~Gl() {
    mjr_freeContext(&context_mj);
    mjv_freeScene(&scene);
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
    if (context) OSMesaDestroyContext(context);
  }
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height)
    : width_(width), height_(height), gl_(std::make_unique<Gl>()) {
  if (width < 64 || height < 64 || width > 4096 || height > 4096) {
    throw tla::InvalidInput("size: expected 64..4096 pixels each way, got " + std::to_string(width) + "x" +
                            std::to_string(height));
  }
  Gl& gl = *gl_;
  mjv_defaultScene(&gl.scene);
  mjr_defaultContext(&gl.context_mj);
  gl.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl.context) throw tla::InvalidInput("render: OSMesa could not create an OpenGL context");
  gl.buffer.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if (!OSMesaMakeCurrent(gl.context, gl.buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw tla::InvalidInput("render: OSMesa could not make its context current");
  }
  gl.model = mj_copyModel(nullptr, model);
  gl.model->vis.global.offwidth = width;
  gl.model->vis.global.offheight = height;
  gl.data = mj_makeData(gl.model);
  for (int g = 0; g < gl.model->ngeom; ++g) has_floor_ = has_floor_ || gl.model->geom_type[g] == mjGEOM_PLANE;
  mjv_defaultCamera(&gl.camera);
  mjv_defaultOption(&gl.option);
  mjv_makeScene(gl.model, &gl.scene, kMaxGeoms);
  mjr_makeContext(gl.model, &gl.context_mj, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl.context_mj);
  if (gl.context_mj.currentBuffer != mjFB_OFFSCREEN) throw tla::InvalidInput("render: no offscreen buffer");
  // Follow the root body from the side, far enough to see the whole robot.
  gl.camera.type = mjCAMERA_TRACKING;
  gl.camera.trackbodyid = gl.model->nbody > 1 ? 1 : 0;
  gl.camera.distance = std::max(2.5, 1.2 * gl.model->stat.extent);
  gl.camera.azimuth = 90.0;
  gl.camera.elevation = -10.0;
  bottom_up_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  frame_.resize(bottom_up_.size());
}

OffscreenRenderer::~OffscreenRenderer() = default;

const std::vector<unsigned char>& OffscreenRenderer::render(const mjData* data, const Overlay& overlay) {
  Gl& gl = *gl_;
  OSMesaMakeCurrent(gl.context, gl.buffer.data(), GL_UNSIGNED_BYTE, width_, height_);
  mj_copyData(gl.data, gl.model, data);
  mjv_updateScene(gl.model, gl.data, &gl.option, nullptr, &gl.camera, mjCAT_ALL, &gl.scene);
  // Marks across the floor every metre, alternately dark and light, around the robot.
  const double x0 = std::floor(gl.data->qpos[0] / kMarkSpacing) * kMarkSpacing;
  for (int i = -8; i <= 8 && has_floor_ && gl.scene.ngeom < gl.scene.maxgeom; ++i) {
    const mjtNum size[3] = {0.02, 1.5, 0.001};
    const mjtNum pos[3] = {x0 + i * kMarkSpacing, 0.0, 0.001};
    const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const bool even = (static_cast<long>(std::llround(pos[0] / kMarkSpacing)) % 2) == 0;
    const float rgba[4] = {even ? 0.2f : 0.5f, even ? 0.25f : 0.55f, even ? 0.3f : 0.6f, 1.0f};
    mjv_initGeom(&gl.scene.geoms[gl.scene.ngeom++], mjGEOM_BOX, size, pos, mat, rgba);
  }
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &gl.scene, &gl.context_mj);
  // The timeline: one cell per step, the steps to come in dark grey.
  if (overlay.timeline_length > 0) {
    const double cell = static_cast<double>(width_) / overlay.timeline_length;
    mjr_rectangle({0, 0, width_, kStripHeight}, 0.15f, 0.15f, 0.15f, 1.0f);
    for (std::size_t i = 0; i < overlay.timeline.size(); ++i) {
      const int left = static_cast<int>(std::floor(static_cast<double>(i) * cell));
      const int right = std::max(left + 1, static_cast<int>(std::floor(static_cast<double>(i + 1) * cell)));
      const auto& rgb = overlay.timeline[i].rgb;
      mjr_rectangle({left, 0, right - left, kStripHeight}, rgb[0], rgb[1], rgb[2], 1.0f);
    }
  }
  const mjrRect text_area = {0, kStripHeight, width_, height_ - kStripHeight};
  if (!overlay.top_left.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, text_area, overlay.top_left.c_str(), nullptr, &gl.context_mj);
  }
  if (!overlay.top_right.empty()) {
    mjr_overlay(mjFONT_BIG, mjGRID_TOPRIGHT, text_area, overlay.top_right.c_str(), nullptr, &gl.context_mj);
  }
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &gl.context_mj);
  // OpenGL's rows run bottom up; a video's top down.
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::copy_n(bottom_up_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row,
                frame_.data() + static_cast<std::size_t>(y) * row);
  }
  return frame_;
}

}  // namespace tla_ros
