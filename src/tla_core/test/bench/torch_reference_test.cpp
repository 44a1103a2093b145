// bench/torch_reference.py computes the same TD3 update and gate update as ours: from our initial
// weights and our batches, its networks after a few updates match ours. The target policy noise
// is off (it is drawn from each side's own generator), so the check covers everything but the
// noise: the targets, both critics' losses, the delayed actor step, Adam and the Polyak averaging.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/common/rng.h"

namespace tla {
namespace {

constexpr int kStateDim = 5, kActionDim = 2, kBatch = 64;
// Wide enough that the products run on oneDNN as well as on OpenBLAS (nn/gemm picks by shape).
const std::vector<int> kHidden = {40, 24};

Matrix uniform(int rows, int cols, Rng& rng) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  return m;
}

TransitionBatch random_batch(Rng& rng) {
  TransitionBatch b;
  b.state = uniform(kStateDim, kBatch, rng);
  b.action = uniform(kActionDim, kBatch, rng);
  b.next_state = uniform(kStateDim, kBatch, rng);
  b.reward = uniform(1, kBatch, rng);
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

void write_networks(std::ostream& out, const Td3& td3, const GateQ& gate) {
  out << "{\"actor\":";
  write_network(out, td3.actor());
  out << ",\"critic1\":";
  write_network(out, td3.critic1());
  out << ",\"critic2\":";
  write_network(out, td3.critic2());
  out << ",\"actor_target\":";
  write_network(out, td3.actor_target());
  out << ",\"critic1_target\":";
  write_network(out, td3.critic1_target());
  out << ",\"critic2_target\":";
  write_network(out, td3.critic2_target());
  out << ",\"gate\":";
  write_network(out, gate.network());
  out << '}';
}

TEST(TorchReference, ComputesOurTd3AndGateUpdates) {
  if (std::system("python3 -c 'import torch' >/dev/null 2>&1") != 0) {
    FAIL() << "python3 cannot import torch: install python3-torch (scripts/install.sh)";
  }
  Td3Config td3_config;
  td3_config.hidden = kHidden;
  td3_config.policy_noise = 0.0f;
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
        << kHidden[1] << "],\"initial\":";
    write_networks(out, td3, gate);
    out << ",\"batches\":[";
    // Four TD3 updates, so that two carry the actor step and the target update, each followed
    // by a gate update on the same batch, bootstrapped on the targets as they are then.
    for (std::size_t i = 0; i < batches.size(); ++i) {
      td3.update(batches[i]);
      gate.update(batches[i], td3);
      out << (i ? "," : "");
      write_batch(out, batches[i]);
    }
    out << "],\"final\":";
    write_networks(out, td3, gate);
    out << "}\n";
  }
  const std::string command = std::string("python3 '") + TLA_TORCH_REFERENCE + "' --check '" + file.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) output += line;
  const int status = pclose(pipe);
  std::filesystem::remove(file);
  std::printf("%s", output.c_str());
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("torch_check ok"), std::string::npos) << output;
}

}  // namespace
}  // namespace tla
