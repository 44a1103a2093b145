// state.bin of a run's checkpoint, the same whether tla_train or the node graph wrote it (so
// either can resume the other's run): the resolved config, the training step and wall time, the
// sim's part (SimDriver::save, which in the graph the sim node sends the learner), the learner's
// part and the run recorder's. The replay buffers are beside it (run/checkpoint_store.h).
#pragma once

#include <cstdint>
#include <string>

#include "tla_core/common/archive.h"
#include "tla_core/run/run_recorder.h"
#include "tla_core/tla/learner.h"

namespace tla {

struct RunStateHeader {
  std::string config_yaml;
  std::uint64_t step = 0;
  double wall_seconds = 0.0;
  std::string sim_state;  // SimDriver::save's bytes
};

std::string save_run_state(const RunStateHeader& header, const Learner& learner, OpenEpisodes open,
                           const RunRecorder& recorder);

// Reads a state.bin (source names it in errors): checks it is of the run configured by
// config_yaml, restores learner and recorder (just built from that config) and returns the
// header. Throws InvalidInput naming what does not match. A checkpoint written before a config
// key existed lacks that key: it is of the same run when the key is at its default.
RunStateHeader restore_run_state(const std::string& bytes, const std::string& source, const std::string& config_yaml,
                                 Learner& learner, RunRecorder& recorder);

}  // namespace tla
