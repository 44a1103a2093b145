#include "tla_core/run/crash_point.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>

#include "tla_core/common/error.h"

namespace tla {

CheckpointStageHook crash_point(const std::string& spec) {
  unsigned long long step = 0;
  char stage[16] = {0};
  if (std::sscanf(spec.c_str(), "checkpoint:%llu:%15s", &step, stage) != 2 ||
      (std::string(stage) != "replay" && std::string(stage) != "state")) {
    throw InvalidInput("crash point: expected checkpoint:<step>:replay or checkpoint:<step>:state, got '" + spec + "'");
  }
  const std::string at(stage);
  return [step, at](std::uint64_t checkpoint_step, const char* done) {
    if (checkpoint_step != step || at != done) return;
    std::fflush(stdout);
    ::kill(::getpid(), SIGKILL);
  };
}

}  // namespace tla
