// Tabular Q-values, kept in a one-layer linear Mlp: Q(input, action) = weight(0)(action, input),
// biases unused (zero). Stored that way the tables travel, are shape-checked and saved exactly
// like the networks (PolicyWeights of layer sizes [inputs, actions]). All values start at 0.
#pragma once

#include "tla_core/nn/mlp.h"

namespace tla {

Mlp make_q_table(int inputs, int actions);
float q_value(const Mlp& table, int input, int action);
float max_q(const Mlp& table, int input);
// The action of highest value; ties go to the lowest action.
int greedy_action(const Mlp& table, int input);
// One Q-learning step: Q <- Q + alpha (target - Q). Returns the squared TD error.
float q_update(Mlp& table, int input, int action, float target, float alpha);

}  // namespace tla
