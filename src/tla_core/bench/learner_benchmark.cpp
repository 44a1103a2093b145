// How fast the learner computes, against this machine's own GEMM throughput, for the Pendulum
// (3 -> 1), Hopper (11 -> 3) and Ant (111 -> 8) shapes with the paper's 400-300 networks:
//   actor inference for one state, one TD3 update, one gate update, one full TLA step (slow TD3
//   + gate + fast TD3 on batches of 256) on one and on two threads, and the TLA step's matrix
//   products alone on OpenBLAS, oneDNN's sgemm, oneDNN's matmul, and nn/gemm's pick by shape.
// Prints, per shape, the MACs of a TLA step, the MAC/s it achieves and that as a fraction of the
// fastest library's and of one core's FMA limit (registers only), and the TLA step on two
// threads (the learner's default) against one and against both cores' FMA limit at once; each
// product on each library; then PyTorch's time for the same TD3 update and TLA step on the same
// shapes, timed in alternation with ours on one thread and on two (bench/torch_comparison.cpp),
// and the replay memory of a full learner.
//   rosrun tla_core learner_benchmark
// TLA_SKIP_PRODUCTS=1 skips the table by product, TLA_SKIP_TORCH=1 the PyTorch reference,
// TLA_SKIP_MEMORY=1 the replay memory.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "tla_core/agents/gate_q.h"
#include "tla_core/common/flush_denormals.h"
#include "tla_core/common/process.h"
#include "tla_core/common/rng.h"
#include "tla_core/common/worker_thread.h"
#include "tla_core/nn/adam.h"
#include "tla_core/nn/gemm.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/run/train_config.h"
#include "tla_core/tla/tla_learner.h"

#include "learner_workload.h"
#include "torch_comparison.h"

namespace {

using bench::kBatch;
using bench::kShapes;
using bench::random_matrix;
using bench::Shape;

std::vector<int> sizes(int in, int out) { return {in, bench::kHidden[0], bench::kHidden[1], out}; }

// The passes one TLA step runs on each kind of network, on average (an actor and its critic's
// input gradient are updated every 2nd step). A backward pass for the weights computes every
// layer's weight gradient and every layer's input gradient but the first; one for the input
// only (the actor's loss through the critic) every layer's input gradient and no weights.
//   TD3 update: target actor + 2 target critics forward, 2 critics forward and backward for the
//   weights; every 2nd update the actor forward, critic 1 forward and backward for its input,
//   actor backward for the weights.
//   Gate update: slow target actor + target critic 1 forward, gate forward and backward.
struct NetworkPasses {
  std::vector<int> sizes;
  int forward;
  int weight_backward;
  int input_backward;
};

std::vector<NetworkPasses> tla_step_passes(const Shape& s) {
  return {{sizes(s.state_dim, s.action_dim), 4, 1, 0},
          {sizes(s.state_dim + s.action_dim, 1), 10, 4, 1},
          {sizes(s.state_dim + s.action_dim, 2), 1, 1, 0}};
}

// The GEMM work of those passes (biases ignored).
double tla_step_macs(const Shape& s) {
  double macs = 0.0;
  for (const NetworkPasses& n : tla_step_passes(s)) {
    for (std::size_t l = 0; l + 1 < n.sizes.size(); ++l) {
      const int products = n.forward + n.weight_backward * (l == 0 ? 1 : 2) + n.input_backward;
      macs += static_cast<double>(n.sizes[l]) * n.sizes[l + 1] * kBatch * products;
    }
  }
  return macs;
}

// An actor with PyTorch's initial weights and one random state for it.
struct ActorAndState {
  tla::Mlp actor;
  tla::Vector state;
};

ActorAndState actor_and_state(const Shape& shape) {
  tla::Rng rng(1);
  tla::Mlp actor(sizes(shape.state_dim, shape.action_dim), tla::OutputActivation::kTanh, 1.0f);
  actor.init_uniform(rng);
  return {actor, random_matrix(shape.state_dim, 1, rng).col(0)};
}

void actor_inference(benchmark::State& state, Shape shape) {
  const ActorAndState a = actor_and_state(shape);
  for (auto _ : state) {
    tla::Vector action = a.actor.forward(a.state);
    benchmark::DoNotOptimize(action.data());
  }
}

// The same actor on Eigen's gemv (OpenBLAS sgemv), layer by layer: the single-state pass before
// nn/packed_mlp, timed beside it as the baseline.
void actor_inference_gemv(benchmark::State& state, Shape shape) {
  const ActorAndState a = actor_and_state(shape);
  for (auto _ : state) {
    tla::Vector x = a.state;
    for (int l = 0; l < a.actor.layer_count(); ++l) {
      tla::Vector z = a.actor.bias(l);
      z.noalias() += a.actor.weight(l) * x;
      x = l + 1 < a.actor.layer_count() ? tla::Vector(z.cwiseMax(0.0f)) : z;
    }
    tla::Vector action = x.array().tanh();
    benchmark::DoNotOptimize(action.data());
  }
}

// One Adam step of a Hopper-shaped critic whose gradients are tiny (1e-20, so their squares and
// the second moments are denormal), as after many training steps on weights that barely move:
// with and without flushing denormals (what the training step does).
void adam_step_denormal(benchmark::State& state, bool flush) {
  tla::Rng rng(3);
  tla::Mlp critic(sizes(14, 1), tla::OutputActivation::kLinear);
  critic.init_uniform(rng);
  tla::Adam adam(critic, tla::AdamConfig{});
  tla::MlpGradients grads = critic.zero_gradients();
  for (tla::Matrix& w : grads.weight) w.setConstant(1e-20f);
  for (tla::Vector& b : grads.bias) b.setConstant(1e-20f);
  for (auto _ : state) {
    if (flush) {
      const tla::FlushDenormals flushing;
      adam.step(critic, grads);
    } else {
      adam.step(critic, grads);
    }
  }
}

// One core's arithmetic limit: multiply-accumulates on registers only, twelve independent chains
// of the widest vectors the build targets (16 floats with AVX-512, else 8), enough to keep both
// FMA units busy through their latency, and no memory. A product streams its operands through
// the caches as well, so no GEMM reaches this; the gap between the two shows how much the
// caches cost at the time of the run (on a VM it swings with the hour: docs/benchmarks.md).
#if defined(__AVX512F__)
constexpr int kLanes = 16;
#else
constexpr int kLanes = 8;
#endif
using Floats = float __attribute__((vector_size(kLanes * sizeof(float))));

// Each chain starts from its own value: chains the compiler could prove equal it would merge.
// noipa: a call the compiler knew to be pure it would hoist out of the timing loop.
__attribute__((noipa)) Floats fma_chains(long rounds, float start) {
  const Floats zero{};
  Floats a0 = zero + start, a1 = zero + 2 * start, a2 = zero + 3 * start, a3 = zero + 4 * start;
  Floats a4 = zero + 5 * start, a5 = zero + 6 * start, a6 = zero + 7 * start, a7 = zero + 8 * start;
  Floats a8 = zero + 9 * start, a9 = zero + 10 * start, a10 = zero + 11 * start, a11 = zero + 12 * start;
  const Floats scale = zero + 0.9999f, shift = zero + 0.0001f;
  for (long r = 0; r < rounds; ++r) {
    a0 = a0 * scale + shift, a1 = a1 * scale + shift, a2 = a2 * scale + shift, a3 = a3 * scale + shift;
    a4 = a4 * scale + shift, a5 = a5 * scale + shift, a6 = a6 * scale + shift, a7 = a7 * scale + shift;
    a8 = a8 * scale + shift, a9 = a9 * scale + shift, a10 = a10 * scale + shift, a11 = a11 * scale + shift;
  }
  return ((a0 + a1) + (a2 + a3)) + ((a4 + a5) + (a6 + a7)) + ((a8 + a9) + (a10 + a11));
}

constexpr long kFmaRounds = 1000000;  // per call of fma_chains

// The rate of `chains` calls of fma_chains per iteration.
void set_fma_rate(benchmark::State& state, int chains) {
  const double macs = chains * 12.0 * kLanes * kFmaRounds;
  state.counters["GMAC/s"] = benchmark::Counter(macs * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

void fma_limit(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(fma_chains(kFmaRounds, 0.001f));
  set_fma_rate(state, 1);
}

// The same chains on this thread and a helper at once: the limit of the two-thread step. On a VM
// this falls below twice one core's when the host runs other work on the same physical cores
// (here it swung from minute to minute: docs/benchmarks.md).
void fma_limit_both_cores(benchmark::State& state) {
  tla::WorkerThread helper;
  for (auto _ : state) {
    helper.run_beside([] { benchmark::DoNotOptimize(fma_chains(kFmaRounds, 0.002f)); },
                      [] { benchmark::DoNotOptimize(fma_chains(kFmaRounds, 0.001f)); });
  }
  set_fma_rate(state, 2);
}

// One TD3 update or one TLA step (slow TD3 + gate + fast TD3), on one core or spread over both
// (the learner's default, parallel_updates).
void learner_update(benchmark::State& state, Shape shape, bench::LearnerUpdate update, bool two_threads) {
  bench::LearnerWorkload workload(shape, update, two_threads);
  workload.warm_up(4);
  for (auto _ : state) workload.step();
  if (update == bench::LearnerUpdate::kTlaStep) {
    state.counters["GMAC/s"] =
        benchmark::Counter(tla_step_macs(shape) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  }
}

void gate_update(benchmark::State& state, Shape shape) {
  tla::Rng rng(3);
  const tla::Td3 slow = bench::make_td3(shape, 1);
  tla::GateQ gate(shape.state_dim, shape.action_dim, bench::gate_config(), tla::Rng(4));
  const auto batches = bench::random_batches(shape, rng);
  std::size_t i = 0;
  const tla::FlushDenormals flush;  // as the learner runs it
  for (auto _ : state) gate.update(batches[i++ % batches.size()], slow);
}

// The physical limit: each library (OpenBLAS, oneDNN's sgemm, oneDNN's matmul) on exactly the
// products of a TLA step (tla_step_passes), and nn/gemm as the networks call it, each product
// on the library it picks by shape: the forward product Y = W X, the weight gradient dW = dY Xᵀ
// and the input gradient dX = Wᵀ dY.
// No library: each product on the one nn/gemm picks.
void gemm(benchmark::State& state, Shape shape, std::optional<tla::GemmLibrary> library) {
  tla::Rng rng(7);
  struct Layer {
    tla::Matrix w, x, y, dy, dw, dx;
    int forward, weight_gradient, input_gradient;
  };
  std::vector<Layer> layers;
  for (const NetworkPasses& n : tla_step_passes(shape)) {
    for (std::size_t l = 0; l + 1 < n.sizes.size(); ++l) {
      const int in = n.sizes[l], out = n.sizes[l + 1];
      layers.push_back({random_matrix(out, in, rng), random_matrix(in, kBatch, rng), tla::Matrix(out, kBatch),
                        random_matrix(out, kBatch, rng), tla::Matrix(out, in), tla::Matrix(in, kBatch), n.forward,
                        n.weight_backward, n.weight_backward * (l == 0 ? 0 : 1) + n.input_backward});
    }
  }
  const auto product = [&library](const tla::Matrix& a, tla::Transpose op_a, const tla::Matrix& b,
                                  tla::Transpose op_b, tla::Matrix& c) {
    if (library) {
      tla::gemm(a, op_a, b, op_b, c, *library);
    } else {
      tla::gemm(a, op_a, b, op_b, c);
    }
  };
  using tla::Transpose;
  for (auto _ : state) {
    for (Layer& p : layers) {
      for (int k = 0; k < p.forward; ++k) product(p.w, Transpose::kNo, p.x, Transpose::kNo, p.y);
      for (int k = 0; k < p.weight_gradient; ++k) product(p.dy, Transpose::kNo, p.x, Transpose::kYes, p.dw);
      for (int k = 0; k < p.input_gradient; ++k) product(p.w, Transpose::kYes, p.dy, Transpose::kNo, p.dx);
    }
    benchmark::ClobberMemory();
  }
  const double macs = tla_step_macs(shape);
  state.counters["GMAC/s"] = benchmark::Counter(macs * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["GMAC"] = macs * 1e-9;
}

class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.aggregate_name != "median") continue;
      const auto it = run.counters.find("GMAC/s");
      if (it != run.counters.end()) gmacs_[run.run_name.function_name] = it->second.value;
      milliseconds_[run.run_name.function_name] =
          run.GetAdjustedRealTime() * 1e3 / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
  }
  // Median wall time per iteration of each benchmark that ran, e.g. "td3_update/Hopper".
  const std::map<std::string, double>& milliseconds() const { return milliseconds_; }
  void print() const {
    std::printf("\n%-10s %9s %11s %9s %8s %8s %8s %9s %17s %9s\n", "shape", "TLA GMAC", "TLA GMAC/s", "OpenBLAS",
                "sgemm", "matmul", "by shape", "fraction", "2 threads GMAC/s", "speed-up");
    for (const Shape& s : kShapes) {
      const std::string suffix = std::string("/") + s.name;
      const auto step = gmacs_.find("tla_step" + suffix);
      const auto openblas = gmacs_.find("gemm_openblas" + suffix);
      const auto sgemm = gmacs_.find("gemm_onednn_sgemm" + suffix);
      const auto matmul = gmacs_.find("gemm_onednn_matmul" + suffix);
      const auto by_shape = gmacs_.find("gemm_by_shape" + suffix);
      const auto two = gmacs_.find("tla_step_two_threads" + suffix);
      if (step == gmacs_.end() || openblas == gmacs_.end() || sgemm == gmacs_.end() || matmul == gmacs_.end() ||
          by_shape == gmacs_.end()) {
        continue;
      }
      const double fastest = std::max({openblas->second, sgemm->second, matmul->second});
      std::printf("%-10s %9.3f %11.1f %9.1f %8.1f %8.1f %8.1f %8.1f%%", s.name, tla_step_macs(s) * 1e-9, step->second,
                  openblas->second, sgemm->second, matmul->second, by_shape->second, 100.0 * step->second / fastest);
      if (two != gmacs_.end()) std::printf(" %17.1f %8.2fx", two->second, two->second / step->second);
      std::printf("\n");
    }
    std::printf(
        "GMAC/s on the TLA step's products: OpenBLAS, oneDNN's sgemm and matmul each on all of them, and\n"
        "by shape, each on the library nn/gemm picks. fraction: the TLA step's over the fastest single library's\n");
    for (const Shape& s : kShapes) {
      const auto packed = milliseconds_.find(std::string("actor_inference/") + s.name);
      const auto gemv = milliseconds_.find(std::string("actor_inference_gemv/") + s.name);
      if (packed == milliseconds_.end() || gemv == milliseconds_.end()) continue;
      std::printf("actor inference %-9s %6.2f us packed, %6.2f us gemv: %.2fx\n", s.name, packed->second * 1e3,
                  gemv->second * 1e3, gemv->second / packed->second);
    }
    const auto flushed = milliseconds_.find("adam_step_denormal/flushed");
    const auto not_flushed = milliseconds_.find("adam_step_denormal/not_flushed");
    if (flushed != milliseconds_.end() && not_flushed != milliseconds_.end()) {
      std::printf("Adam step on denormal moments: %.3f ms with denormals flushed, %.3f ms without: %.1fx\n",
                  flushed->second, not_flushed->second, not_flushed->second / flushed->second);
    }
    const auto fma = gmacs_.find("fma_limit");
    if (fma != gmacs_.end()) {
      std::printf("One core's FMA limit (registers only, no memory): %.1f GMAC/s. Against it, per shape:", fma->second);
      for (const Shape& s : kShapes) {
        const auto step = gmacs_.find(std::string("tla_step/") + s.name);
        const auto sgemm = gmacs_.find(std::string("gemm_onednn_sgemm/") + s.name);
        if (step == gmacs_.end() || sgemm == gmacs_.end()) continue;
        std::printf(" %s step %.0f %%, sgemm %.0f %%;", s.name, 100.0 * step->second / fma->second,
                    100.0 * sgemm->second / fma->second);
      }
      std::printf("\n");
    }
    const auto both = gmacs_.find("fma_limit_both_cores");
    if (both != gmacs_.end()) {
      std::printf("Both cores' FMA limit at once: %.1f GMAC/s. Against it, the two-thread step:", both->second);
      for (const Shape& s : kShapes) {
        const auto two = gmacs_.find(std::string("tla_step_two_threads/") + s.name);
        if (two != gmacs_.end()) std::printf(" %s %.0f %%;", s.name, 100.0 * two->second / both->second);
      }
      std::printf("\n");
    }
    const char* core = std::getenv("OPENBLAS_CORETYPE");
    std::printf("OPENBLAS_CORETYPE=%s, one BLAS thread\n", core ? core : "(unset)");
  }

 private:
  std::map<std::string, double> gmacs_;
  std::map<std::string, double> milliseconds_;
};

// Each distinct product of a TLA step on each library, in alternation (the VM's speed drifts),
// the best of 15 bursts of at least 60 million multiply-accumulates each: the evidence for
// nn/gemm's choice by shape.
void report_products_by_library() {
  constexpr tla::GemmLibrary kLibraries[] = {tla::GemmLibrary::kOpenBlas, tla::GemmLibrary::kOneDnnSgemm,
                                             tla::GemmLibrary::kOneDnnMatmul};
  using tla::Transpose;
  struct Product {
    const char* kind;
    Transpose op_a, op_b;
    tla::Matrix a, b;
  };
  std::printf("\nEach product of a TLA step on each library, us (best of 15 bursts in alternation), * = nn/gemm's pick:\n"
              "%-9s %-9s %-15s %10s %10s %10s\n", "shape", "product", "m x k x n", "OpenBLAS", "sgemm", "matmul");
  tla::Rng rng(9);
  for (const Shape& shape : kShapes) {
    std::set<std::tuple<int, int, int>> seen;
    for (const NetworkPasses& n : tla_step_passes(shape)) {
      for (std::size_t l = 0; l + 1 < n.sizes.size(); ++l) {
        const int in = n.sizes[l], out = n.sizes[l + 1];
        std::vector<Product> products = {
            {"forward", Transpose::kNo, Transpose::kNo, random_matrix(out, in, rng), random_matrix(in, kBatch, rng)},
            {"dW", Transpose::kNo, Transpose::kYes, random_matrix(out, kBatch, rng), random_matrix(in, kBatch, rng)},
            {"dX", Transpose::kYes, Transpose::kNo, random_matrix(out, in, rng), random_matrix(out, kBatch, rng)}};
        for (int kind = 0; kind < 3; ++kind) {
          const bool computed = kind != 2 || l > 0 || n.input_backward > 0;  // a first layer's dX only for the actor's loss
          if (!computed || !seen.insert({kind, in, out}).second) continue;
          const Product& p = products[kind];
          const Eigen::Index m = p.op_a == Transpose::kNo ? p.a.rows() : p.a.cols();
          const Eigen::Index k = p.op_a == Transpose::kNo ? p.a.cols() : p.a.rows();
          const Eigen::Index cols = p.op_b == Transpose::kNo ? p.b.cols() : p.b.rows();
          const double macs = static_cast<double>(m) * k * cols;
          const int burst = std::max(2, static_cast<int>(6e7 / macs));
          double best[3] = {1e30, 1e30, 1e30};
          tla::Matrix c;
          for (int round = 0; round < 15; ++round) {
            for (int i = 0; i < 3; ++i) {
              const auto start = std::chrono::steady_clock::now();
              for (int r = 0; r < burst; ++r) tla::gemm(p.a, p.op_a, p.b, p.op_b, c, kLibraries[i]);
              const std::chrono::duration<double, std::micro> took = std::chrono::steady_clock::now() - start;
              best[i] = std::min(best[i], took.count() / burst);
            }
          }
          const tla::GemmLibrary pick = tla::gemm_library(p.a, p.op_a, p.b, p.op_b);
          const std::string dims = std::to_string(m) + "x" + std::to_string(k) + "x" + std::to_string(cols);
          std::printf("%-9s %-9s %-15s", shape.name, p.kind, dims.c_str());
          for (int i = 0; i < 3; ++i) std::printf(" %9.1f%s", best[i], kLibraries[i] == pick ? "*" : " ");
          std::printf("\n");
        }
      }
    }
  }
  std::fflush(stdout);
}

double peak_resident_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Peak resident memory of a TLA learner with the Ant shapes and the paper's replay capacity of
// 1e6, once its replay buffers are full (no updates: start_steps is beyond the fill).
void report_replay_memory() {
  const Shape ant = kShapes[2];
  const double before = peak_resident_mib();
  // slow_period 1: a window closes every step, so the slow and gate buffers fill as fast as the fast one.
  tla::TrainConfig config =
      tla::resolve_config("", {"replay_capacity=1000000", "start_steps=100000000", "slow_period=1"});
  tla::TlaLearner learner(ant.state_dim, ant.action_dim, 1.0f, config.learner_config(1.0f), 0);
  tla::Rng rng(8);
  tla::StepRecord record;
  record.state = random_matrix(ant.state_dim, 1, rng).col(0);
  record.next_state = record.state;
  record.slow_action = random_matrix(ant.action_dim, 1, rng).col(0);
  record.action = record.slow_action;
  const std::uint64_t steps = 1000000;
  for (std::uint64_t t = 0; t < steps; ++t) {
    record.total_step = t;
    record.episode = t / 1000;
    record.step = static_cast<int>(t % 1000);
    record.truncated = record.step == 999;
    learner.observe(record);
  }
  std::printf("\nreplay memory, Ant shapes (111 -> 8), capacity 1e6, buffers holding %zu / %zu / %zu transitions:\n"
              "  peak resident %.0f MiB (%.0f MiB before the learner)\n",
              learner.slow_buffer().size(), learner.fast_buffer().size(), learner.gate_buffer().size(),
              peak_resident_mib(), before);
}

template <typename Fn, typename... Args>
void add(const std::string& name, Fn fn, const Args&... args) {
  // Wall time, also for the rates: the two-thread step's main thread sleeps while the helper works,
  // so its CPU time would overstate the step's speed.
  benchmark::RegisterBenchmark(name.c_str(), fn, args...)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true)
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  tla::configure_process();
  add("adam_step_denormal/flushed", adam_step_denormal, true);
  add("adam_step_denormal/not_flushed", adam_step_denormal, false);
  add("fma_limit", fma_limit);
  add("fma_limit_both_cores", fma_limit_both_cores);
  for (const Shape& shape : kShapes) {
    const std::string suffix = std::string("/") + shape.name;
    add("actor_inference" + suffix, actor_inference, shape);
    add("actor_inference_gemv" + suffix, actor_inference_gemv, shape);
    using bench::LearnerUpdate;
    add("td3_update" + suffix, learner_update, shape, LearnerUpdate::kTd3, false);
    add("td3_update_two_threads" + suffix, learner_update, shape, LearnerUpdate::kTd3, true);
    add("gate_update" + suffix, gate_update, shape);
    add("tla_step" + suffix, learner_update, shape, LearnerUpdate::kTlaStep, false);
    add("tla_step_two_threads" + suffix, learner_update, shape, LearnerUpdate::kTlaStep, true);
    using Library = std::optional<tla::GemmLibrary>;
    add("gemm_openblas" + suffix, gemm, shape, Library(tla::GemmLibrary::kOpenBlas));
    add("gemm_onednn_sgemm" + suffix, gemm, shape, Library(tla::GemmLibrary::kOneDnnSgemm));
    add("gemm_onednn_matmul" + suffix, gemm, shape, Library(tla::GemmLibrary::kOneDnnMatmul));
    add("gemm_by_shape" + suffix, gemm, shape, Library());
  }
  benchmark::Initialize(&argc, argv);
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print();
  if (std::getenv("TLA_SKIP_PRODUCTS") == nullptr) report_products_by_library();
  if (std::getenv("TLA_SKIP_TORCH") == nullptr) {
    // The shapes whose TD3 update ran here (--benchmark_filter may have left some out).
    std::vector<Shape> shapes;
    for (const Shape& shape : kShapes) {
      if (reporter.milliseconds().count(std::string("td3_update/") + shape.name) != 0) shapes.push_back(shape);
    }
    bench::compare_with_torch(shapes);
  }
  if (std::getenv("TLA_SKIP_MEMORY") == nullptr) report_replay_memory();
  return 0;
}
