// bench/torch_reference.py computes the same TD3 update and gate update as ours: from our initial
// weights and our batches, its losses at every update and its networks after the last one match
// ours, and the constants it times with are our defaults. The losses catch what Adam's normalised
// steps would hide in the weights: a loss scaled by a constant, or the gate reading the slow
// targets before they moved instead of after, which a Polyak rate of 0.25 (instead of 0.005)
// makes visible. The target policy noise is off: each side draws it from its own generator.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "learner_workload.h"

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/common/rng.h"

namespace tla {
namespace {

constexpr int kStateDim = 5, kActionDim = 2, kBatch = 64;
// Wide enough that the products run on oneDNN as well as on OpenBLAS (nn/gemm picks by shape).
const std::vector<int> kHidden = {40, 24};

// The script's exit status when python3 cannot import torch.
constexpr int kNoTorch = 3;

using bench::random_matrix;

// Some transitions end an episode, so the not_done mask is checked too.
TransitionBatch random_batch(Rng& rng) {
  TransitionBatch b;
  b.state = random_matrix(kStateDim, kBatch, rng);
  b.action = random_matrix(kActionDim, kBatch, rng);
  b.next_state = random_matrix(kStateDim, kBatch, rng);
  b.reward = random_matrix(1, kBatch, rng);
  b.not_done = Matrix::Ones(1, kBatch);
  for (int i = 0; i < kBatch; i += 7) b.not_done(0, i) = 0.0f;
  for (int i = 0; i < kBatch; ++i) b.choice.push_back(static_cast<int>(rng.uniform_int(2)));
  return b;
}

// A matrix as JSON rows, row by row as PyTorch holds it; %.9g keeps every float's bits.
void write_rows(std::ostream& out, const Matrix& m) {
  out << '[';
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out << (r ? ",[" : "[");
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      char number[32];
      std::snprintf(number, sizeof number, "%.9g", m(r, c));
      out << (c ? "," : "") << number;
    }
    out << ']';
  }
  out << ']';
}

void write_network(std::ostream& out, const Mlp& net) {
  out << '[';
  for (int l = 0; l < net.layer_count(); ++l) {
    out << (l ? "," : "") << "{\"weight\":";
    write_rows(out, net.weight(l));
    out << ",\"bias\":";
    write_rows(out, net.bias(l).transpose());
    out << '}';
  }
  out << ']';
}

// Rows are transitions, as PyTorch's batches.
void write_batch(std::ostream& out, const TransitionBatch& b) {
  const std::pair<const char*, const Matrix*> fields[] = {
      {"state", &b.state}, {"action", &b.action}, {"next_state", &b.next_state},
      {"reward", &b.reward}, {"not_done", &b.not_done}};
  out << '{';
  for (const auto& [name, m] : fields) {
    out << '"' << name << "\":";
    write_rows(out, m->transpose());
    out << ',';
  }
  out << "\"choice\":[";
  for (std::size_t i = 0; i < b.choice.size(); ++i) out << (i ? "," : "") << b.choice[i];
  out << "]}";
}

// Our losses of one update, as the script reports its own: the critics' (mse(Q1, y) + mse(Q2, y)),
// the actor's (-mean Q1(s, pi(s)), only on an update with the actor step) and the gate's.
void write_losses(std::ostream& out, const Td3& td3, bool actor_step, const GateQ& gate) {
  char text[160];
  std::snprintf(text, sizeof text, "{\"critic\":%.9g,\"actor\":", td3.last_losses().critic);
  out << text;
  if (actor_step) {
    std::snprintf(text, sizeof text, "%.9g", td3.last_losses().actor);
    out << text;
  } else {
    out << "null";
  }
  std::snprintf(text, sizeof text, ",\"gate\":%.9g}", gate.last_loss());
  out << text;
}

void write_networks(std::ostream& out, const Td3& td3, const GateQ& gate) {
  const std::pair<const char*, const Mlp*> networks[] = {
      {"actor", &td3.actor()},
      {"critic1", &td3.critic1()},
      {"critic2", &td3.critic2()},
      {"actor_target", &td3.actor_target()},
      {"critic1_target", &td3.critic1_target()},
      {"critic2_target", &td3.critic2_target()},
      {"gate", &gate.network()}};
  out << '{';
  for (const auto& [name, net] : networks) {
    out << (name == networks[0].first ? "\"" : ",\"") << name << "\":";
    write_network(out, *net);
  }
  out << '}';
}

// Runs the script's check on the file; its output, and its exit status (-1 if it did not exit).
std::pair<std::string, int> run_check(const std::filesystem::path& file) {
  const std::string command = std::string("python3 '") + TLA_TORCH_REFERENCE + "' --check '" + file.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {"popen failed", -1};
  std::string output;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) output += line;
  const int status = pclose(pipe);
  return {output, status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

TEST(TorchReference, ComputesOurTd3AndGateUpdates) {
  const Td3Config defaults;
  const GateConfig gate_defaults;
  Td3Config td3_config;
  td3_config.hidden = kHidden;
  td3_config.policy_noise = 0.0f;
  td3_config.polyak = 0.25f;
  Td3 td3(kStateDim, kActionDim, 1.0f, td3_config, Rng(11), Rng(12));
  GateConfig gate_config;
  gate_config.hidden = kHidden;
  GateQ gate(kStateDim, kActionDim, gate_config, Rng(13));
  Rng rng(14);
  std::vector<TransitionBatch> batches;
  for (int i = 0; i < 4; ++i) batches.push_back(random_batch(rng));

  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("torch_reference_test_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(file);
    out << "{\"state_dim\":" << kStateDim << ",\"action_dim\":" << kActionDim << ",\"hidden\":[" << kHidden[0] << ','
        << kHidden[1] << "],\"polyak\":" << td3_config.polyak << ",\"defaults\":{";
    char text[256];
    std::snprintf(text, sizeof text,
                  "\"learning_rate\":%.9g,\"discount\":%.9g,\"polyak\":%.9g,\"policy_noise\":%.9g,"
                  "\"noise_clip\":%.9g,\"policy_frequency\":%d,\"gate_learning_rate\":%.9g,\"gate_discount\":%.9g},"
                  "\"initial\":",
                  defaults.learning_rate, defaults.discount, defaults.polyak, defaults.policy_noise, defaults.noise_clip,
                  defaults.policy_frequency, gate_defaults.learning_rate, gate_defaults.discount);
    out << text;
    write_networks(out, td3, gate);
    out << ",\"updates\":[";
    // Four TD3 updates, so that two carry the actor step and the target update, each followed
    // by a gate update on the same batch, bootstrapped on the targets as they are then.
    for (std::size_t i = 0; i < batches.size(); ++i) {
      td3.update(batches[i]);
      gate.update(batches[i], td3);
      out << (i ? "," : "") << "{\"batch\":";
      write_batch(out, batches[i]);
      out << ",\"losses\":";
      write_losses(out, td3, td3.iterations() % td3_config.policy_frequency == 0, gate);
      out << '}';
    }
    out << "],\"final\":";
    write_networks(out, td3, gate);
    out << "}\n";
  }
  const auto [output, status] = run_check(file);
  std::filesystem::remove(file);
  // The project's test command installs python3-torch, so a missing torch fails here too.
  ASSERT_NE(status, kNoTorch) << "python3 cannot import torch: install python3-torch (scripts/install.sh)\n" << output;
  std::printf("%s", output.c_str());  // the largest differences, for the log
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("torch_check ok"), std::string::npos) << output;
}

}  // namespace
}  // namespace tla
