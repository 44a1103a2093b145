// The gate acting: its choice for a window from the state and the action the window would hold
// (TLA: whether the fast layer acts; TempoRL: how long to repeat). agents/gate_q.h learns the
// Q-network it chooses with; agents/tabular_policy.h has the gridworlds' table-driven gate.
#pragma once

#include "tla_core/common/observation.h"
#include "tla_core/common/rng.h"
#include "tla_core/nn/mlp.h"

namespace tla {

struct GateChoice {
  int choice = 0;        // the output chosen: TLA 1 = open the fast layer; TempoRL: repeat - 1
  bool open = false;     // TLA: the fast policy acts for the window (choice == 1)
  bool explored = false;
  Vector q_values;       // empty during warm-up
};

// The gate's choice for a window from the state and the action the window would hold.
class GateChooser {
 public:
  virtual ~GateChooser() = default;
  virtual GateChoice choose(const Mlp& gate_q, const Observation& obs, const Vector& held_action) = 0;
};

// Epsilon-greedy over the gate Q-network's outputs (ties go to the lowest output: TLA keeps the
// slow action, TempoRL repeats the least). Uniformly random during warm-up.
class GatePolicy final : public GateChooser {
 public:
  GatePolicy(float epsilon, EpisodeRng rng, int choices = 2);
  GateChoice choose(const Mlp& gate_q, const Observation& obs, const Vector& held_action) override;

 private:
  float epsilon_;
  EpisodeRng rng_;
  int choices_;
};

}  // namespace tla
