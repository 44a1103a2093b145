#include "tla_core/agents/gate_policy.h"

namespace tla {

GatePolicy::GatePolicy(float epsilon, EpisodeRng rng, int choices)
    : epsilon_(epsilon), rng_(std::move(rng)), choices_(choices) {}

GateChoice GatePolicy::choose(const Mlp& gate_q, const Observation& obs, const Vector& held_action) {
  const ActMode mode = obs.mode;
  const Vector& state = obs.state;
  Rng& rng = rng_.of(obs.episode, mode == ActMode::kEval);
  GateChoice choice;
  if (mode == ActMode::kWarmup) {
    choice.choice = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(choices_)));
    choice.open = choice.choice == 1;
    choice.explored = true;
    return choice;
  }
  Vector input(state.size() + held_action.size());
  input << state, held_action;
  choice.q_values = gate_q.forward(input);
  if (mode == ActMode::kExplore && rng.uniform() < epsilon_) {
    choice.choice = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(choices_)));
    choice.explored = true;
  } else {
    int best = 0;
    for (int i = 1; i < choice.q_values.size(); ++i) {
      if (choice.q_values[i] > choice.q_values[best]) best = i;
    }
    choice.choice = best;
  }
  choice.open = choice.choice == 1;
  return choice;
}

FixedEvaluationGate::FixedEvaluationGate(std::unique_ptr<GateChooser> learned, bool open)
    : learned_(std::move(learned)), open_(open) {}

GateChoice FixedEvaluationGate::choose(const Mlp& gate_q, const Observation& obs, const Vector& held_action) {
  GateChoice choice = learned_->choose(gate_q, obs, held_action);
  if (obs.mode != ActMode::kEval) return choice;
  choice.choice = open_ ? 1 : 0;
  choice.open = open_;
  choice.explored = false;
  return choice;
}

}  // namespace tla
