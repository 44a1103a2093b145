#include "learner_workload.h"

#include <chrono>

#include "tla_core/tla/agent_updates.h"

namespace bench {
namespace {

constexpr int kBatchCount = 16;

tla::TransitionBatch random_batch(const Shape& shape, tla::Rng& rng) {
  tla::TransitionBatch b;
  b.state = random_matrix(shape.state_dim, kBatch, rng);
  b.action = random_matrix(shape.action_dim, kBatch, rng);
  b.next_state = random_matrix(shape.state_dim, kBatch, rng);
  b.reward = random_matrix(1, kBatch, rng);
  b.not_done = tla::Matrix::Ones(1, kBatch);
  for (int i = 0; i < kBatch; ++i) b.choice.push_back(static_cast<int>(rng.uniform_int(2)));
  return b;
}

}  // namespace

tla::Matrix random_matrix(int rows, int cols, tla::Rng& rng) {
  tla::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  return m;
}

std::vector<tla::TransitionBatch> random_batches(const Shape& shape, tla::Rng& rng) {
  std::vector<tla::TransitionBatch> batches;
  for (int i = 0; i < kBatchCount; ++i) batches.push_back(random_batch(shape, rng));
  return batches;
}

tla::Td3 make_td3(const Shape& shape, std::uint64_t seed) {
  tla::Td3Config config;
  config.hidden = kHidden;
  return tla::Td3(shape.state_dim, shape.action_dim, 1.0f, config, tla::Rng(seed, "init"), tla::Rng(seed, "noise"));
}

tla::GateConfig gate_config() {
  tla::GateConfig config;
  config.hidden = kHidden;
  return config;
}

const char* to_string(LearnerUpdate update) { return update == LearnerUpdate::kTd3 ? "TD3 update" : "TLA step"; }

LearnerWorkload::LearnerWorkload(const Shape& shape, LearnerUpdate update, bool two_threads)
    : update_(update),
      batches_([&shape] {
        tla::Rng rng(5);
        return random_batches(shape, rng);
      }()),
      slow_(make_td3(shape, 1)),
      fast_(make_td3(shape, 2)),
      gate_(shape.state_dim, shape.action_dim, gate_config(), tla::Rng(6)),
      helper_(two_threads ? std::make_unique<tla::WorkerThread>() : nullptr) {}

void LearnerWorkload::warm_up(int steps) {
  for (int k = 0; k < steps; ++k) step();
}

void LearnerWorkload::step() {
  const tla::TransitionBatch& batch = batches_[next_batch_++ % batches_.size()];
  tla::AgentUpdates updates;
  updates.slow = {&slow_, &batch};
  if (update_ == LearnerUpdate::kTlaStep) {
    updates.fast = {&fast_, &batch};
    updates.gate = &gate_;
    updates.gate_batch = &batch;
    updates.gate_bootstrap = &slow_;
  }
  if (helper_) {
    tla::run_on_two_threads(updates, *helper_);
  } else {
    tla::run_in_sequence(updates);
  }
}

double LearnerWorkload::mean_step_ms(int steps) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) step();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / steps;
}

}  // namespace bench
