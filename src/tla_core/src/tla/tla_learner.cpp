#include "tla_core/tla/tla_learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/common/vector_check.h"
#include "tla_core/tla/agent_updates.h"

namespace tla {

void TlaLearner::load(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate) {
  copy_parameters(slow_actor, slow_.mutable_actor(), "slow");
  copy_parameters(fast_actor, fast_.mutable_actor(), "fast");
  copy_parameters(gate, gate_.mutable_network(), "gate");
}

TlaLearner::TlaLearner(int state_dim, int action_dim, float max_action, const LearnerConfig& config,
                       std::uint64_t seed)
    : state_dim_(state_dim),
      action_dim_(action_dim),
      config_(config),
      slow_(state_dim, action_dim, max_action, config.td3, Rng(seed, "learner/slow/init"),
            Rng(seed, "learner/slow/target_noise")),
      fast_(state_dim, action_dim, max_action, config.td3, Rng(seed, "learner/fast/init"),
            Rng(seed, "learner/fast/target_noise")),
      gate_(state_dim, action_dim, config.gate, Rng(seed, "learner/gate/init")),
      // An agent that does not learn keeps a one-slot buffer, not a million.
      slow_buffer_(state_dim, action_dim, config.layers.slow ? config.replay_capacity : 1),
      fast_buffer_(state_dim, action_dim, config.layers.fast ? config.replay_capacity : 1),
      gate_buffer_(state_dim, action_dim, config.layers.gate ? config.replay_capacity : 1),
      slow_sampler_(seed, "learner/slow/replay"),
      fast_sampler_(seed, "learner/fast/replay"),
      gate_sampler_(seed, "learner/gate/replay"),
      streams_{Stream{RecordSequence(), TransitionBuilder(config.rewards),
                      RepetitionBuilder(config.gate.discount, config.gate.choices)}} {
  if (config.batch_size < 1) {
    throw InvalidInput("batch_size: expected >= 1, got " + std::to_string(config.batch_size));
  }
}

ValidThrough TlaLearner::valid_through() const {
  constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t now = version();
  const auto actor_through = [now](const Td3& td3) {
    return now + static_cast<std::uint64_t>(td3.updates_until_actor_steps()) - 1;
  };
  const Layers& layers = config_.layers;
  return {layers.slow ? actor_through(slow_) : kNever, layers.fast ? actor_through(fast_) : kNever,
          layers.gate ? now : kNever};
}

void TlaLearner::check_values(const StepRecord& r) const {
  check_vector(r.state, state_dim_, "state");
  check_vector(r.next_state, state_dim_, "next_state");
  check_vector(r.slow_action, action_dim_, "slow_action");
  check_vector(r.action, action_dim_, "action");
  if (r.gate) check_vector(r.fast_action, action_dim_, "fast_action");
  if (!std::isfinite(r.reward)) throw InvalidInput("reward: expected a finite number");
}

void TlaLearner::validate(const StepRecord& r) const {
  check_values(r);
  if (r.actor >= streams_.size()) {  // the group's first record starts its stream
    if (r.step != 0) throw InvalidInput("step: expected 0 for actor group " + std::to_string(r.actor) + "'s first record, got " + std::to_string(r.step));
    return;
  }
  const Stream& in = streams_[r.actor];
  in.sequence.check(r);
  if (config_.gate_chooses_repeat) in.repetitions.check(r);
}

TlaLearner::Stream& TlaLearner::stream(std::uint32_t actor) {
  while (streams_.size() <= actor) {
    streams_.push_back(Stream{RecordSequence(), TransitionBuilder(config_.rewards),
                              RepetitionBuilder(config_.gate.discount, config_.gate.choices)});
  }
  return streams_[actor];
}

std::vector<NamedBuffer> TlaLearner::replay() {
  std::vector<NamedBuffer> buffers;
  if (config_.layers.slow) buffers.push_back({"slow", &slow_buffer_});
  if (config_.layers.fast) buffers.push_back({"fast", &fast_buffer_});
  if (config_.layers.gate) buffers.push_back({"gate", &gate_buffer_});
  return buffers;
}

void TlaLearner::save(ArchiveWriter& out, OpenEpisodes open) const {
  const bool dropped = open == OpenEpisodes::kDropped;
  if (streams_.size() > 1 && !dropped) {
    throw InvalidInput("checkpoint: a learner of several actor groups takes one only with the episodes in progress dropped");
  }
  const Stream& only = streams_.front();
  if (!dropped && (!only.builder.idle() || !only.repetitions.idle())) {
    throw InvalidInput("checkpoint: the learner is inside an episode (checkpoints fall between episodes)");
  }
  out.tag("tla learner");
  slow_.save(out);
  fast_.save(out);
  gate_.save(out);
  for (const Rng* sampler : {&slow_sampler_, &fast_sampler_, &gate_sampler_}) out.string(sampler->state());
  stats_.save(out);
  // Dropped: as a stream just started, which takes its group up at an episode's start.
  (dropped ? RecordSequence() : only.sequence).save(out);
}

void TlaLearner::restore(ArchiveReader& in) {
  in.expect("tla learner");
  slow_.restore(in, "slow TD3");
  fast_.restore(in, "fast TD3");
  gate_.restore(in, "gate");
  for (Rng* sampler : {&slow_sampler_, &fast_sampler_, &gate_sampler_}) {
    try {
      sampler->set_state(in.string());
    } catch (const InvalidInput& e) {
      in.fail(std::string("replay sampler: ") + e.what());
    }
  }
  stats_.restore(in);
  streams_.front().sequence.restore(in);
}

void TlaLearner::observe(const StepRecord& record) {
  store(record);
  if (record.total_step >= config_.start_steps) update_once();
}

void TlaLearner::store(const StepRecord& record) {
  validate(record);
  Stream& in = stream(record.actor);
  in.sequence.accept(record);

  const BuiltTransitions built = in.builder.add(record);
  const auto store = [](ReplayBuffer& buffer, const LearningTransition& t) {
    buffer.add(t.state, t.action, t.next_state, t.reward, t.done, t.choice);
  };
  const Layers& layers = config_.layers;
  if (layers.fast) store(fast_buffer_, built.fast);
  if (layers.slow) {
    for (const auto& t : built.slow) store(slow_buffer_, t);
  }
  if (layers.gate && config_.gate_chooses_repeat) {
    for (const auto& t : in.repetitions.add(record)) store(gate_buffer_, t);
  } else if (layers.gate) {
    for (const auto& t : built.gate) store(gate_buffer_, t);
  }
  ++stats_.transitions;
}

void TlaLearner::update_once() {
  const auto started = std::chrono::steady_clock::now();
  update();
  stats_.update_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ++stats_.updates;
  stats_.slow = slow_.last_losses();
  stats_.fast = fast_.last_losses();
  stats_.gate_loss = gate_.last_loss();
}

void TlaLearner::update() {
  const Layers& layers = config_.layers;
  AgentUpdates updates;
  if (layers.slow && slow_buffer_.size() > 0) {
    slow_buffer_.sample(config_.batch_size, slow_sampler_, slow_batch_);
    updates.slow = {&slow_, &slow_batch_};
  }
  if (layers.fast) {
    fast_buffer_.sample(config_.batch_size, fast_sampler_, fast_batch_);
    updates.fast = {&fast_, &fast_batch_};
  }
  if (layers.gate && gate_buffer_.size() > 0) {
    gate_buffer_.sample(config_.batch_size, gate_sampler_, gate_batch_);
    updates.gate = &gate_;
    updates.gate_batch = &gate_batch_;
    updates.gate_bootstrap = config_.gate_chooses_repeat ? &fast_ : &slow_;
  }
  if (config_.parallel_updates) {
    if (!update_helper_) update_helper_ = std::make_unique<WorkerThread>();
    run_on_two_threads(updates, *update_helper_);
  } else {
    run_in_sequence(updates);
  }
}

}  // namespace tla
