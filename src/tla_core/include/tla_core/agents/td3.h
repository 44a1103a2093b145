// TD3 (Fujimoto et al. 2018): deterministic actor, twin critics, target policy smoothing,
// delayed actor and target updates.
#pragma once

#include <cstdint>
#include <vector>

#include "tla_core/common/rng.h"
#include "tla_core/nn/adam.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/replay/replay_buffer.h"

namespace tla {

struct Td3Config {
  std::vector<int> hidden = {400, 300};
  float learning_rate = 3e-4f;
  float discount = 0.99f;
  float polyak = 0.005f;        // target update rate (the paper's TD3 tau)
  float policy_noise = 0.2f;    // times max_action
  float noise_clip = 0.5f;      // times max_action
  int policy_frequency = 2;
};

struct Td3Losses {
  float critic = 0.0f;
  float actor = 0.0f;
};

class Td3 {
 public:
  // init_rng draws the initial weights, noise_rng the target policy noise.
  Td3(int state_dim, int action_dim, float max_action, const Td3Config& config, Rng init_rng,
      Rng noise_rng);

  // One update: begin_update, update_critic(0), update_critic(1), update_actor, end_update.
  void update(const TransitionBatch& batch);
  // The same update in phases, for a caller that steps the twin critics on two threads:
  // begin_update first (batch must outlive the update); then update_critic(0) and (1), in any
  // order or concurrently; update_actor once critic 0 has stepped (it reads only that critic);
  // end_update once all of them are done.
  void begin_update(const TransitionBatch& batch);
  // begin_update's first product, the target policy on the batch's next states, comes in two
  // halves of the batch (columns [0, n/2) and [n/2, n)) so that two threads can share it: each
  // writes its half of actions (sized action_dim x n beforehand), then begin_update(batch,
  // actions) goes on from there. begin_update(batch) computes both halves itself, so the bits are
  // the same either way. The two halves may run concurrently, but beside nothing else of this TD3.
  void target_actions(const TransitionBatch& batch, int half, Matrix& actions);
  void begin_update(const TransitionBatch& batch, const Matrix& actions);
  void update_critic(int index);
  void update_actor();  // does nothing but every policy_frequency-th update
  void end_update();
  // Whether the update in progress steps the actor and moves the target networks at end_update.
  bool update_moves_targets() const { return actor_due(); }
  // How many more updates until one steps the actor: 1 when the next one does.
  int updates_until_actor_steps() const {
    return config_.policy_frequency - static_cast<int>(iterations_ % config_.policy_frequency);
  }
  // y = r + not_done * discount * min(Q1', Q2')(s', clip(pi'(s') + clip(noise)))
  Matrix critic_target(const TransitionBatch& batch);

  const Mlp& actor() const { return actor_; }
  const Mlp& actor_target() const { return actor_target_; }
  const Mlp& critic1() const { return critic1_; }
  const Mlp& critic1_target() const { return critic1_target_; }
  const Mlp& critic2() const { return critic2_; }
  const Mlp& critic2_target() const { return critic2_target_; }
  Mlp& mutable_actor() { return actor_; }
  int action_dim() const { return actor_.output_size(); }
  long iterations() const { return iterations_; }
  const Td3Losses& last_losses() const { return losses_; }
  float max_action() const { return max_action_; }
  // A checkpoint's copy of everything an update reads: the six networks, the three optimisers,
  // the update count, the last losses and the target noise's random stream. Between updates only.
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in, const std::string& what);

 private:
  Td3Config config_;
  float max_action_;
  Rng noise_rng_;
  Mlp actor_, actor_target_;
  Mlp critic1_, critic2_, critic1_target_, critic2_target_;
  Adam actor_optimizer_, critic1_optimizer_, critic2_optimizer_;
  long iterations_ = 0;
  Td3Losses losses_;
  bool actor_due() const { return iterations_ % config_.policy_frequency == 0; }

  Matrix critic_target(const TransitionBatch& batch, Matrix next_action);
  void begin_update_with_target(const TransitionBatch& batch, Matrix target);
  // Throws InvalidInput (naming caller) unless actions is action_dim x the batch's size.
  void check_target_actions(const TransitionBatch& batch, const Matrix& actions, const char* caller) const;

  // The update in progress: its batch, critic target and each critic's squared error.
  const TransitionBatch* batch_ = nullptr;
  Matrix target_;
  float squared_error_[2] = {0.0f, 0.0f};
  // Reused between updates so an update allocates little; each phase that may run beside
  // another has its own (critic 1: trace_a_, critic 2: trace_b_, the actor step: trace_c_ and
  // actor_joint_ besides critic 1's trace; each half of the target actions its own too).
  Mlp::Trace trace_a_, trace_b_, trace_c_, target_action_traces_[2];
  MlpGradients critic1_grads_, critic2_grads_, actor_grads_;
  Matrix joint_, actor_joint_;
};

// Stacks state (rows on top) and action into one critic input.
void concat_rows(const Matrix& top, const Matrix& bottom, Matrix& out);

}  // namespace tla
