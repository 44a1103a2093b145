// The order a learner accepts step records in: nothing lost, repeated or stale.
#pragma once

#include <cstdint>

#include "tla_core/common/observation.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

// Checks a record's sequence against the last one accepted (nothing lost, repeated or stale).
class RecordSequence {
 public:
  // Throws InvalidInput naming the field if the record does not follow the last accepted one.
  void check(const StepRecord& record) const;
  void accept(const StepRecord& record);
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in);

 private:
  bool has_last_ = false;
  std::uint64_t last_episode_ = 0;
  int last_step_ = 0;
  bool last_ended_ = true;
  std::uint64_t last_total_step_ = 0;
};

}  // namespace tla
