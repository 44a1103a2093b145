#include "tla_core/envs/mujoco_env.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tla_core/common/data_directory.h"
#include "tla_core/common/error.h"

namespace tla {

std::string model_directory() {
  if (const char* dir = std::getenv("TLA_MODEL_DIR")) return dir;
  return data_directory("tla_core", "models", TLA_MODEL_DIR);
}

void MujocoEnv::ModelDeleter::operator()(mjModel_* model) const { mj_deleteModel(model); }
void MujocoEnv::DataDeleter::operator()(mjData_* data) const { mj_deleteData(data); }

MujocoEnv::MujocoEnv(std::string name, const std::string& model_file, int frame_skip, int observation_size)
    : name_(std::move(name)), frame_skip_(frame_skip) {
  const std::string path = model_directory() + "/" + model_file;
  char error[1000] = "";
  model_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!model_) throw InvalidInput("model: cannot load " + path + ": " + error);
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw InvalidInput("model: cannot allocate data for " + path);

  const int nu = model_->nu;
  action_spec_.low = Vector(nu);
  action_spec_.high = Vector(nu);
  for (int i = 0; i < nu; ++i) {
    action_spec_.low[i] = static_cast<float>(model_->actuator_ctrlrange[2 * i]);
    action_spec_.high[i] = static_cast<float>(model_->actuator_ctrlrange[2 * i + 1]);
  }
  observation_spec_.low = Vector::Constant(observation_size, -INFINITY);
  observation_spec_.high = Vector::Constant(observation_size, INFINITY);
  result_.observation = Vector::Zero(observation_size);
}

MujocoEnv::~MujocoEnv() = default;

double MujocoEnv::dt() const { return model_->opt.timestep * frame_skip_; }

std::vector<JointReading> MujocoEnv::joints() const {
  std::vector<JointReading> out;
  for (int j = 0; j < model_->njnt; ++j) {
    const int type = model_->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
    const char* name = mj_id2name(model_.get(), mjOBJ_JOINT, j);
    out.push_back({name ? name : "joint" + std::to_string(j), data_->qpos[model_->jnt_qposadr[j]],
                   data_->qvel[model_->jnt_dofadr[j]]});
  }
  return out;
}

Vector MujocoEnv::reset(std::uint64_t seed) {
  rng_ = Rng(seed);
  return reset();
}

Vector MujocoEnv::reset() {
  mj_resetData(model_.get(), data_.get());
  add_reset_noise();
  mj_forward(model_.get(), data_.get());
  steps_ = 0;
  Vector obs = Vector::Zero(observation_spec_.size());
  observe(obs);
  return obs;
}

void MujocoEnv::add_uniform_noise_to_state(double scale) {
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = model_->qpos0[i] + rng_.uniform(-scale, scale);
  for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = rng_.uniform(-scale, scale);
}

void MujocoEnv::add_uniform_normal_noise_to_state(double qpos_scale, double qvel_stddev) {
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = model_->qpos0[i] + rng_.uniform(-qpos_scale, qpos_scale);
  for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = rng_.normal(0.0, qvel_stddev);
}

void MujocoEnv::positions_and_velocities(int first_qpos, double velocity_clip, Vector& out) const {
  const int nq = model_->nq, nv = model_->nv;
  for (int i = first_qpos; i < nq; ++i) out[i - first_qpos] = static_cast<float>(data_->qpos[i]);
  for (int i = 0; i < nv; ++i) {
    out[nq - first_qpos + i] = static_cast<float>(std::clamp(data_->qvel[i], -velocity_clip, velocity_clip));
  }
}

double MujocoEnv::forward_reward(const Vector& action, double position_before, double alive_bonus,
                                 double control_weight) const {
  return (forward_position() - position_before) / dt() + alive_bonus -
         control_weight * static_cast<double>(action.squaredNorm());
}

void MujocoEnv::add_reset_noise() { add_uniform_noise_to_state(0.005); }

double MujocoEnv::forward_position() const { return data_->qpos[0]; }

void MujocoEnv::set_state(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
  if (qpos.size() != model_->nq || qvel.size() != model_->nv) {
    throw InvalidInput("state: expected " + std::to_string(model_->nq) + " qpos and " + std::to_string(model_->nv) +
                       " qvel values");
  }
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = qpos[i];
  for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = qvel[i];
  mj_forward(model_.get(), data_.get());
}

const StepResult& MujocoEnv::step(const Vector& action) {
  validate_action(action, action_spec_);
  const double position_before = forward_position();
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = static_cast<double>(action[i]);
  for (int k = 0; k < frame_skip_; ++k) mj_step(model_.get(), data_.get());
  after_physics();
  ++steps_;
  const Outcome o = outcome(action, position_before);
  StepResult& result = result_;
  observe(result.observation);
  result.reward = o.reward;
  result.terminal = o.terminal;
  result.truncated = !o.terminal && steps_ >= kMaxSteps;
  return result;
}

}  // namespace tla
