// The learner's work that learner_benchmark times, on its shapes: random batches, and one TD3
// update or one TLA step (slow TD3, gate, fast TD3) on the learner's one- or two-thread schedule.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/common/rng.h"
#include "tla_core/common/worker_thread.h"

namespace bench {

struct Shape {
  const char* name;
  int state_dim;
  int action_dim;
};
inline constexpr Shape kShapes[] = {{"Pendulum", 3, 1}, {"Hopper", 11, 3}, {"Ant", 111, 8}};
inline constexpr int kBatch = 256;
inline const std::vector<int> kHidden = {400, 300};

// Uniform(-1, 1) entries.
tla::Matrix random_matrix(int rows, int cols, tla::Rng& rng);
// Batches of kBatch random transitions with random gate choices. Updates cycle through several:
// one batch repeated would be fitted ever more closely and drive gradients into denormal floats,
// which time the CPU's slow path instead of the learner.
std::vector<tla::TransitionBatch> random_batches(const Shape& shape, tla::Rng& rng);
tla::Td3 make_td3(const Shape& shape, std::uint64_t seed);
tla::GateConfig gate_config();

enum class LearnerUpdate { kTd3, kTlaStep };
const char* to_string(LearnerUpdate update);

// One update after another over cycled batches, as the learner runs them: in sequence on this
// thread, or spread over this thread and a helper (tla/agent_updates, the learner's default).
class LearnerWorkload {
 public:
  LearnerWorkload(const Shape& shape, LearnerUpdate update, bool two_threads);
  // Untimed steps, as a learner's first: a new helper thread makes its oneDNN matmul primitives
  // (one JIT compilation per shape, kept per thread) on its first step, and Google Benchmark
  // starts a benchmark several times, each time with a new workload.
  void warm_up(int steps);
  void step();
  // Mean wall time of one step over `steps` consecutive ones, in ms.
  double mean_step_ms(int steps);

 private:
  LearnerUpdate update_;
  std::vector<tla::TransitionBatch> batches_;
  tla::Td3 slow_;
  tla::Td3 fast_;
  tla::GateQ gate_;
  std::unique_ptr<tla::WorkerThread> helper_;  // null on one thread
  std::size_t next_batch_ = 0;
};

}  // namespace bench
