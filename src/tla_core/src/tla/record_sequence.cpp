#include "tla_core/tla/record_sequence.h"

#include <string>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"

namespace tla {

void RecordSequence::check(const StepRecord& r) const {
  if (r.step < 0) throw InvalidInput("step: expected >= 0, got " + std::to_string(r.step));
  if (has_last_ && r.total_step <= last_total_step_) {
    throw InvalidInput("total_step: expected > " + std::to_string(last_total_step_) + " (stale or duplicate), got " +
                       std::to_string(r.total_step));
  }
  if (r.step > 0) {
    const bool continues = has_last_ && !last_ended_ && r.episode == last_episode_ && r.step == last_step_ + 1;
    if (!continues) {
      throw InvalidInput("step: expected step 0 or the step after episode " + std::to_string(last_episode_) +
                         " step " + std::to_string(last_step_) + ", got episode " + std::to_string(r.episode) +
                         " step " + std::to_string(r.step));
    }
  }
}

void RecordSequence::accept(const StepRecord& record) {
  has_last_ = true;
  last_episode_ = record.episode;
  last_step_ = record.step;
  last_ended_ = record.terminal || record.truncated;
  last_total_step_ = record.total_step;
}

void RecordSequence::save(ArchiveWriter& out) const {
  out.tag("record sequence");
  out.boolean(has_last_);
  out.u64(last_episode_);
  out.i64(last_step_);
  out.boolean(last_ended_);
  out.u64(last_total_step_);
}

void RecordSequence::restore(ArchiveReader& in) {
  in.expect("record sequence");
  has_last_ = in.boolean();
  last_episode_ = in.u64();
  last_step_ = static_cast<int>(in.i64());
  last_ended_ = in.boolean();
  last_total_step_ = in.u64();
}

}  // namespace tla
