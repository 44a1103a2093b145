// render_episode: one evaluation episode of a trained MuJoCo run, rendered offscreen to a video.
//   rosrun tla_ros render_episode RUN_DIR [--episode K] [--out FILE.mp4|.gif] [--still FILE.png]
//       [--weights RUN_DIR/checkpoints/step_N]
// The run's final weights (or a checkpoint's) act deterministically on the run's evaluation env
// (the start states of evaluate.launch: episode K of the evaluation, seeded seed + 100). Each
// frame says which layer chose the action (the slow layer repeating its window's action, or the
// fast layer with the gate open), the decisions so far and the return; the strip along the
// bottom is the gate's timeline, one cell per step.
#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tla_core/common/error.h"
#include "tla_core/envs/mujoco_env.h"
#include "tla_core/run/trainer.h"
#include "tla_ros/render/offscreen_renderer.h"
#include "tla_ros/render/video_writer.h"

namespace {

constexpr std::array<float, 3> kSlowColour = {0.25f, 0.5f, 0.9f};
constexpr std::array<float, 3> kFastColour = {1.0f, 0.55f, 0.1f};

struct Options {
  std::string run_dir;
  std::string weights;  // default: RUN_DIR/weights
  int episode = 0;
  std::string out;
  std::string still;
  int still_step = -1;
  int width = 640;
  int height = 480;
  int stride = 0;  // steps per frame; 0: enough for at most 60 frames a second of env time
};

// What the episode's frames show as it goes.
class EpisodeFrames {
 public:
  EpisodeFrames(const Options& options, const std::string& algo) : options_(options), layered_(algo == "tla") {}

  void on_step(const tla::Observation& obs, const tla::ExecutedAction& action, const tla::Env& env) {
    if (obs.mode != tla::ActMode::kEval) return;
    if (obs.episode != current_episode_) {
      current_episode_ = obs.episode;
      ++episodes_seen_;
    }
    if (episodes_seen_ - 1 != options_.episode) return;
    const auto* mujoco = dynamic_cast<const tla::MujocoEnv*>(&env);
    if (!mujoco) throw tla::InvalidInput("env: " + env.name() + " is not a MuJoCo task; expected Hopper-v2, Walker2d-v2, ...");
    if (!renderer_) start(*mujoco);
    if (obs.step > 0) episode_return_ += obs.reward;
    decisions_ += action.decision;
    timeline_.push_back({action.fast ? kFastColour : kSlowColour});
    const bool still_here = still_ && obs.step == still_step_;
    if (obs.step % stride_ != 0 && !still_here) return;
    const std::vector<unsigned char>& frame = renderer_->render(mujoco->data(), overlay(env, obs, action));
    if (obs.step % stride_ == 0) video_->write(frame);
    if (still_here) still_->write(frame);
    if (still_) last_frame_ = frame;
    last_step_ = obs.step;
  }

  // summary: the episode's, as the run recorded it (its return includes the last step's reward,
  // which no frame shows: the last frame is of the state that step starts from).
  void finish(const tla::EpisodeSummary& summary) {
    if (!video_) {
      throw tla::InvalidInput("--episode: the evaluation has no episode " + std::to_string(options_.episode));
    }
    video_->close();
    std::string still_note;
    if (still_ && still_->frames() == 0) {
      // The episode ended before the still's step: its last frame stands in.
      still_->write(last_frame_);
      still_note = " (the episode ended first: its last frame, step " + std::to_string(last_step_) + ")";
    }
    if (still_) still_->close();
    std::printf("render_episode: wrote %s (%d frames, %dx%d, %.1f fps)%s%s%s\n", out_.c_str(), video_->frames(),
                options_.width, options_.height, fps_, still_ ? " and the still " : "",
                still_ ? options_.still.c_str() : "", still_note.c_str());
    std::printf("render_episode: episode %d: return %.2f over %d steps, %d decisions, %d steps with the gate open\n",
                options_.episode, summary.episode_return, summary.length, summary.decisions, summary.fast_steps);
  }

 private:
  void start(const tla::MujocoEnv& env) {
    const double steps_per_second = 1.0 / env.dt();
    stride_ = options_.stride > 0 ? options_.stride : std::max(1, static_cast<int>(std::ceil(steps_per_second / 60.0)));
    fps_ = steps_per_second / stride_;
    out_ = options_.out.empty() ? options_.run_dir + "/episode" + std::to_string(options_.episode) + ".mp4" : options_.out;
    renderer_.emplace(env.model(), options_.width, options_.height);
    video_.emplace(out_, options_.width, options_.height, fps_);
    if (!options_.still.empty()) {
      still_.emplace(options_.still, options_.width, options_.height, 1.0);
      still_step_ = options_.still_step >= 0 ? options_.still_step : env.max_episode_steps() / 4;
    }
    length_ = env.max_episode_steps();
  }

  tla_ros::OffscreenRenderer::Overlay overlay(const tla::Env& env, const tla::Observation& obs,
                                              const tla::ExecutedAction& action) const {
    tla_ros::OffscreenRenderer::Overlay o;
    char left[256];
    std::snprintf(left, sizeof left, "%s\nstep %d\ndecisions %d\nreturn %.1f", env.name().c_str(), obs.step, decisions_,
                  episode_return_);
    o.top_left = left;
    if (layered_) o.top_right = action.fast ? "FAST layer (gate open)" : "slow layer";
    o.timeline = timeline_;
    o.timeline_length = length_;
    return o;
  }

  const Options& options_;
  bool layered_;
  std::uint64_t current_episode_ = static_cast<std::uint64_t>(-1);
  int episodes_seen_ = 0;
  std::optional<tla_ros::OffscreenRenderer> renderer_;
  std::optional<tla_ros::VideoWriter> video_;
  std::optional<tla_ros::VideoWriter> still_;
  std::string out_;
  int stride_ = 1;
  int still_step_ = -1;
  double fps_ = 0.0;
  int length_ = 0;
  int decisions_ = 0;
  double episode_return_ = 0.0;
  std::vector<tla_ros::OffscreenRenderer::Cell> timeline_;
  std::vector<unsigned char> last_frame_;  // for a still whose step the episode did not reach
  int last_step_ = 0;
};

int render(const Options& options) {
  const std::vector<std::string> overrides = {"steps=0", "replay_capacity=1",
                                              "eval_episodes=" + std::to_string(options.episode + 1)};
  const tla::TrainConfig config = tla::resolve_config(options.run_dir + "/config.yaml", overrides);
  tla::Trainer trainer(config, "");
  trainer.load_weights(options.weights.empty() ? options.run_dir + "/weights" : options.weights);
  EpisodeFrames frames(options, tla::to_string(config.algo));
  trainer.set_step_hook([&](const tla::Observation& obs, const tla::ExecutedAction& action, const tla::Env& env) {
    frames.on_step(obs, action, env);
  });
  const tla::TrainResult result = trainer.run([](const std::string&) {});
  std::vector<tla::EpisodeSummary> evaluation;
  for (const auto& episode : result.episodes) {
    if (episode.evaluation) evaluation.push_back(episode);
  }
  if (static_cast<int>(evaluation.size()) <= options.episode) {
    throw tla::InvalidInput("--episode: the evaluation has no episode " + std::to_string(options.episode));
  }
  frames.finish(evaluation[static_cast<std::size_t>(options.episode)]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Render one evaluation episode of a trained MuJoCo run to a video (MP4 or GIF), offscreen, showing "
               "which layer acted at each step and the decisions so far."};
  Options options;
  app.add_option("run_dir", options.run_dir, "run directory (config.yaml, weights/)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--weights", options.weights, "the weights to act with (default RUN_DIR/weights; a checkpoint: "
                 "RUN_DIR/checkpoints/step_N)")->check(CLI::ExistingDirectory);
  app.add_option("--episode", options.episode, "which evaluation episode (0: the first start state)")->check(CLI::NonNegativeNumber);
  app.add_option("--out", options.out, "the video: .mp4 or .gif (default RUN_DIR/episode<K>.mp4)");
  app.add_option("--still", options.still, "also write one frame as a PNG");
  app.add_option("--still-step", options.still_step, "the step of the still (default: a quarter of the episode)");
  app.add_option("--width", options.width, "pixels (even)");
  app.add_option("--height", options.height, "pixels (even)");
  app.add_option("--stride", options.stride, "env steps per frame (default: at most 60 frames per second of env time)");
  CLI11_PARSE(app, argc, argv);
  // A dead ffmpeg is reported by the failed write, not by SIGPIPE ending the process.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    return render(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_episode: %s\n", e.what());
    return 1;
  }
}
