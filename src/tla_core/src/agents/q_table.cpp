#include "tla_core/agents/q_table.h"

namespace tla {

Mlp make_q_table(int inputs, int actions) { return Mlp({inputs, actions}, OutputActivation::kLinear); }

float q_value(const Mlp& table, int input, int action) { return table.weight(0)(action, input); }

float max_q(const Mlp& table, int input) { return table.weight(0).col(input).maxCoeff(); }

int greedy_action(const Mlp& table, int input) {
  const auto values = table.weight(0).col(input);
  int best = 0;
  for (int a = 1; a < values.size(); ++a) {
    if (values[a] > values[best]) best = a;
  }
  return best;
}

float q_update(Mlp& table, int input, int action, float target, float alpha) {
  float& q = table.weight(0)(action, input);
  const float error = target - q;
  q += alpha * error;
  return error * error;
}

}  // namespace tla
