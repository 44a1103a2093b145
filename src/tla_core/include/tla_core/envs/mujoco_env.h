// Shared machinery of the MuJoCo tasks (Gym "-v2" semantics): one model and one mjData per env
// instance, loaded once from the project's MJCF in tla_core/models/; an env step writes ctrl and
// calls mj_step frame_skip times. Subclasses define the observation, reward, termination and
// reset noise. mujoco.h stays out of this header so that including an env stays cheap.
#pragma once

#include <memory>
#include <string>

#include "tla_core/common/rng.h"
#include "tla_core/envs/env.h"

struct mjModel_;
struct mjData_;

namespace tla {

// Directory of the project's MJCF files (compiled in; TLA_MODEL_DIR overrides it at run time).
std::string model_directory();

class MujocoEnv : public Env {
 public:
  ~MujocoEnv() override;
  MujocoEnv(const MujocoEnv&) = delete;
  MujocoEnv& operator=(const MujocoEnv&) = delete;

  std::string name() const override { return name_; }
  const BoxSpec& observation_spec() const override { return observation_spec_; }
  const BoxSpec& action_spec() const override { return action_spec_; }
  int max_episode_steps() const override { return kMaxSteps; }
  double dt() const override;
  Vector reset(std::uint64_t seed) override;
  Vector reset() override;
  std::string random_state() const override { return rng_.state(); }
  void set_random_state(const std::string& state) override { rng_.set_state(state); }
  const StepResult& step(const Vector& action) override;
  // The model's hinge and slide joints by name, with their qpos and qvel (free and ball joints,
  // of more than one coordinate, are left out: a JointState has one value per joint).
  std::vector<JointReading> joints() const override;

  static constexpr int kMaxSteps = 1000;
  const mjModel_* model() const { return model_.get(); }
  const mjData_* data() const { return data_.get(); }
  int frame_skip() const { return frame_skip_; }
  // For tests: set the joint state (sizes nq and nv) and recompute positions.
  void set_state(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel);

 protected:
  MujocoEnv(std::string name, const std::string& model_file, int frame_skip, int observation_size);

  // What one env step returns, apart from truncation (which the base adds).
  struct Outcome {
    double reward = 0.0;
    bool terminal = false;
  };
  // Writes the observation into out (already of the observation size).
  virtual void observe(Vector& out) const = 0;
  // Called with the data after the frame_skip physics steps; `before` holds qpos[0] and the
  // subclass's own pre-step reading (see pre_step_position).
  virtual Outcome outcome(const Vector& action, double position_before) const = 0;
  // The x position the forward reward is measured from (default: qpos[0]).
  virtual double forward_position() const;
  // Adds the task's reset noise to the initial state (default: qpos, qvel + U(±0.005), the
  // Hopper and Walker2d rule).
  virtual void add_reset_noise();
  // Run after the physics steps, before observe(): e.g. contact forces for Ant.
  virtual void after_physics() {}

  void add_uniform_noise_to_state(double scale);
  // qpos uniform within +-qpos_scale, qvel normal with stddev qvel_stddev.
  void add_uniform_normal_noise_to_state(double qpos_scale, double qvel_stddev);
  // The locomotion observation: qpos from index first_qpos on, then qvel clipped to
  // +-velocity_clip (infinity: unclipped).
  void positions_and_velocities(int first_qpos, double velocity_clip, Vector& out) const;
  // The locomotion reward: forward speed of qpos[0] over the step, plus alive_bonus, minus
  // control_weight * sum(a^2).
  double forward_reward(const Vector& action, double position_before, double alive_bonus, double control_weight) const;
  mjModel_* mutable_model() { return model_.get(); }
  mjData_* mutable_data() { return data_.get(); }
  Rng& rng() { return rng_; }

  BoxSpec observation_spec_;
  BoxSpec action_spec_;

 private:
  struct ModelDeleter {
    void operator()(mjModel_* model) const;
  };
  struct DataDeleter {
    void operator()(mjData_* data) const;
  };

  std::string name_;
  int frame_skip_;
  std::unique_ptr<mjModel_, ModelDeleter> model_;
  std::unique_ptr<mjData_, DataDeleter> data_;
  Rng rng_{0};
  int steps_ = 0;
  StepResult result_;
};

}  // namespace tla
