// The gate acting: its choice for a window from the state and the action the window would hold
// (TLA: whether the fast layer acts; TempoRL: how long to repeat). agents/gate_q.h learns the
// Q-network it chooses with; agents/tabular_policy.h has the gridworlds' table-driven gate.
#pragma once

#include <memory>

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

// A TLA gate whose evaluation episodes hold one choice: open (the fast layer alone) or closed
// (the slow layer alone), to read each layer's part in a trained controller. Training windows
// are the wrapped chooser's; so are the Q-values of every window, which say what the learned
// gate would have chosen.
class FixedEvaluationGate final : public GateChooser {
 public:
  FixedEvaluationGate(std::unique_ptr<GateChooser> learned, bool open);
  GateChoice choose(const Mlp& gate_q, const Observation& obs, const Vector& held_action) override;

 private:
  std::unique_ptr<GateChooser> learned_;
  bool open_;
};

}  // namespace tla
