#include "tla_core/tla/tabular_learner.h"

#include <chrono>
#include <cmath>

#include "tla_core/agents/q_table.h"
#include "tla_core/agents/tabular_policy.h"
#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/common/vector_check.h"

namespace tla {

TabularLearner::TabularLearner(std::shared_ptr<const Env> states, const TabularConfig& config)
    : states_(std::move(states)),
      config_(config),
      slow_(make_q_table(states_->discrete_states(), states_->discrete_actions())),
      fast_(make_q_table(states_->discrete_states(), states_->discrete_actions())),
      gate_(make_q_table(states_->discrete_states() * states_->discrete_actions(), 2)),
      builder_(config.rewards) {
  if (states_->discrete_states() < 1 || states_->discrete_actions() < 1) {
    throw InvalidInput("env: '" + states_->name() + "' has no discrete states and actions for a tabular agent");
  }
}

void TabularLearner::load(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate) {
  copy_parameters(slow_actor, slow_, "slow");
  copy_parameters(fast_actor, fast_, "fast");
  copy_parameters(gate, gate_, "gate");
}

void TabularLearner::save(ArchiveWriter& out, OpenEpisodes open) const {
  if (open == OpenEpisodes::kRefused && !builder_.idle()) {
    throw InvalidInput("checkpoint: the learner is inside an episode (checkpoints fall between episodes)");
  }
  out.tag("tabular learner");
  slow_.save(out);
  fast_.save(out);
  gate_.save(out);
  stats_.save(out);
  (open == OpenEpisodes::kDropped ? RecordSequence() : sequence_).save(out);
  for (const std::size_t count : {stored_.slow, stored_.fast, stored_.gate}) out.u64(count);
}

void TabularLearner::restore(ArchiveReader& in) {
  in.expect("tabular learner");
  slow_.restore(in, "slow table");
  fast_.restore(in, "fast table");
  gate_.restore(in, "gate table");
  stats_.restore(in);
  sequence_.restore(in);
  for (std::size_t* count : {&stored_.slow, &stored_.fast, &stored_.gate}) *count = static_cast<std::size_t>(in.u64());
}

void TabularLearner::validate(const StepRecord& r) const {
  const int dim = states_->observation_spec().size();
  check_vector(r.state, dim, "state");
  check_vector(r.next_state, dim, "next_state");
  states_->state_index(r.state);
  states_->state_index(r.next_state);
  gate_row(*states_, r.state, r.slow_action);  // the action fields must be action indices
  gate_row(*states_, r.state, r.action);
  if (!std::isfinite(r.reward)) throw InvalidInput("reward: expected a finite number");
  sequence_.check(r);
}

void TabularLearner::observe(const StepRecord& record) {
  validate(record);
  sequence_.accept(record);
  const BuiltTransitions built = builder_.add(record);
  ++stats_.transitions;
  if (record.total_step < config_.start_steps) return;
  const auto started = std::chrono::steady_clock::now();

  const float alpha = config_.learning_rate;
  const float discount = config_.discount;
  const auto bootstrap = [&](const Mlp& table, const LearningTransition& t) {
    return t.reward + (t.done ? 0.0f : discount * max_q(table, states_->state_index(t.next_state)));
  };
  const auto action_of = [](const LearningTransition& t) { return static_cast<int>(t.action[0]); };
  const Layers& layers = config_.layers;
  if (layers.slow) {
    for (const auto& t : built.slow) {
      stats_.slow.critic = q_update(slow_, states_->state_index(t.state), action_of(t), bootstrap(slow_, t), alpha);
      ++stored_.slow;
    }
  }
  if (layers.gate) {
    for (const auto& t : built.gate) {
      stats_.gate_loss = q_update(gate_, gate_row(*states_, t.state, t.action), t.choice, bootstrap(slow_, t), alpha);
      ++stored_.gate;
    }
  }
  if (layers.fast) {
    const LearningTransition& t = built.fast;
    stats_.fast.critic = q_update(fast_, states_->state_index(t.state), action_of(t), bootstrap(fast_, t), alpha);
    ++stored_.fast;
  }
  stats_.update_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ++stats_.updates;
}

}  // namespace tla
