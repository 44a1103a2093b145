// Fault injection for the tests of checkpoints: "checkpoint:<step>:<stage>" names a point inside
// the write of the checkpoint at that step (stage "replay": its segments written; "state": its
// state.bin written, MANIFEST not yet) where the process ends itself with SIGKILL, as a crash
// would end it. tla_train --crash-at and the learner node's crash_at parameter take it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace tla {

// (checkpoint step, stage) -> called between the stages of each checkpoint write.
using CheckpointStageHook = std::function<void(std::uint64_t step, const char* stage)>;

// Throws InvalidInput for a spec that is not of that form.
CheckpointStageHook crash_point(const std::string& spec);

}  // namespace tla
