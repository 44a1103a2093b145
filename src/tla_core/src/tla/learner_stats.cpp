#include "tla_core/tla/learner_stats.h"

#include <algorithm>
#include <cstdio>

#include "tla_core/common/archive.h"

namespace tla {

std::string format_step_time(const LearnerStats& now, double wall_seconds, const LearnerStats& since) {
  const std::uint64_t steps = now.transitions - since.transitions;
  const std::uint64_t updates = now.updates - since.updates;
  const double update_seconds = now.update_seconds - since.update_seconds;
  const auto per_step_ms = [&](double seconds) {
    return 1000.0 * seconds / static_cast<double>(std::max<std::uint64_t>(steps, 1));
  };
  char text[160];
  if (updates == 0) {
    std::snprintf(text, sizeof(text), "%.2f ms per step", per_step_ms(wall_seconds));
  } else {
    std::snprintf(text, sizeof(text), "%.2f ms per step: updates %.2f ms each, the rest %.2f ms per step",
                  per_step_ms(wall_seconds), 1000.0 * update_seconds / static_cast<double>(updates),
                  per_step_ms(wall_seconds - update_seconds));
  }
  return text;
}

void LearnerStats::save(ArchiveWriter& out) const {
  out.tag("learner stats");
  out.u64(transitions);
  out.u64(updates);
  out.u64(rejected);
  for (const float loss : {slow.critic, slow.actor, fast.critic, fast.actor, gate_loss}) out.f32(loss);
  out.f64(update_seconds);
}

void LearnerStats::restore(ArchiveReader& in) {
  in.expect("learner stats");
  transitions = in.u64();
  updates = in.u64();
  rejected = in.u64();
  for (float* loss : {&slow.critic, &slow.actor, &fast.critic, &fast.actor, &gate_loss}) *loss = in.f32();
  update_seconds = in.f64();
}

}  // namespace tla
