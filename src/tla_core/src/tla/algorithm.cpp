#include "tla_core/tla/algorithm.h"

#include "tla_core/common/error.h"

namespace tla {

Algorithm algorithm_from_string(const std::string& name) {
  if (name == "tla") return Algorithm::kTla;
  if (name == "td3") return Algorithm::kTd3;
  if (name == "td3_ea") return Algorithm::kTd3Ea;
  if (name == "temporl") return Algorithm::kTempoRl;
  throw InvalidInput("algo: expected one of tla, td3, td3_ea, temporl, got '" + name + "'");
}

std::string to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kTd3:
      return "td3";
    case Algorithm::kTd3Ea:
      return "td3_ea";
    case Algorithm::kTempoRl:
      return "temporl";
    case Algorithm::kTla:
      break;
  }
  return "tla";
}

Layers layers_of(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kTd3:
      return Layers{false, false, true};
    case Algorithm::kTd3Ea:
      return Layers{true, false, false};
    case Algorithm::kTempoRl:
      return Layers{false, true, true};
    case Algorithm::kTla:
      break;
  }
  return Layers{};
}

int window_period(Algorithm algorithm, int slow_period) { return algorithm == Algorithm::kTd3 ? 1 : slow_period; }

bool fixed_gate(Algorithm algorithm) { return algorithm == Algorithm::kTd3; }

bool gate_chooses_repeat(Algorithm algorithm) { return algorithm == Algorithm::kTempoRl; }

}  // namespace tla
