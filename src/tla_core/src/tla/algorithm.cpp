#include "tla_core/tla/algorithm.h"

#include "tla_core/common/error.h"

namespace tla {

Algorithm algorithm_from_string(const std::string& name) {
  if (name == "tla") return Algorithm::kTla;
  if (name == "td3") return Algorithm::kTd3;
  if (name == "td3_ea") return Algorithm::kTd3Ea;
  if (name == "temporl") return Algorithm::kTempoRl;
  if (name == "q") return Algorithm::kQ;
  if (name == "q_ea") return Algorithm::kQEa;
  if (name == "tla_tabular") return Algorithm::kTlaTabular;
  throw InvalidInput("algo: expected one of tla, td3, td3_ea, temporl (continuous actions) or q, q_ea, tla_tabular "
                     "(gridworlds), got '" + name + "'");
}

std::string to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kTd3:
      return "td3";
    case Algorithm::kTd3Ea:
      return "td3_ea";
    case Algorithm::kTempoRl:
      return "temporl";
    case Algorithm::kQ:
      return "q";
    case Algorithm::kQEa:
      return "q_ea";
    case Algorithm::kTlaTabular:
      return "tla_tabular";
    case Algorithm::kTla:
      break;
  }
  return "tla";
}

Layers layers_of(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kTd3:
    case Algorithm::kQ:
      return Layers{false, false, true};
    case Algorithm::kTd3Ea:
    case Algorithm::kQEa:
      return Layers{true, false, false};
    case Algorithm::kTempoRl:
      return Layers{false, true, true};
    case Algorithm::kTla:
    case Algorithm::kTlaTabular:
      break;
  }
  return Layers{};
}

int window_period(Algorithm algorithm, int slow_period) { return fixed_gate(algorithm) ? 1 : slow_period; }

bool fixed_gate(Algorithm algorithm) { return algorithm == Algorithm::kTd3 || algorithm == Algorithm::kQ; }

bool gate_chooses_repeat(Algorithm algorithm) { return algorithm == Algorithm::kTempoRl; }

bool is_tabular(Algorithm algorithm) {
  return algorithm == Algorithm::kQ || algorithm == Algorithm::kQEa || algorithm == Algorithm::kTlaTabular;
}

}  // namespace tla
