#include "tla_core/run/run_state.h"

#include <sstream>

#include "tla_core/common/error.h"
#include "tla_core/run/train_config.h"

namespace tla {
namespace {

constexpr const char* kTag = "tla run checkpoint 1";

// The first line that differs between two configs' YAML, for the error message.
std::string first_difference(const std::string& saved, const std::string& current) {
  std::istringstream left(saved), right(current);
  std::string l, r;
  while (true) {
    const bool more_left = static_cast<bool>(std::getline(left, l));
    const bool more_right = static_cast<bool>(std::getline(right, r));
    if (!more_left && !more_right) return "";
    if (!more_left) l.clear();
    if (!more_right) r.clear();
    if (l != r) return "the checkpoint has '" + l + "', config.yaml '" + r + "'";
  }
}

// Whether a checkpoint's config is the current one. Keys added to TrainConfig since the
// checkpoint was written take their defaults when its YAML is read back.
bool same_config(const std::string& saved, const std::string& current) {
  if (saved == current) return true;
  try {
    TrainConfig config;
    config.load_yaml_text(saved);
    return config.to_yaml() == current;
  } catch (const InvalidInput&) {
    return false;  // a key the current TrainConfig no longer has, or a value it rejects
  }
}

}  // namespace

std::string save_run_state(const RunStateHeader& header, const Learner& learner, OpenEpisodes open,
                           const RunRecorder& recorder) {
  ArchiveWriter out;
  out.tag(kTag);
  out.string(header.config_yaml);
  out.u64(header.step);
  out.f64(header.wall_seconds);
  out.string(header.sim_state);
  learner.save(out, open);
  recorder.save(out);
  return out.release();
}

RunStateHeader restore_run_state(const std::string& bytes, const std::string& source, const std::string& config_yaml,
                                 Learner& learner, RunRecorder& recorder) {
  ArchiveReader in(bytes, source);
  in.expect(kTag);
  RunStateHeader header;
  header.config_yaml = in.string();
  if (!same_config(header.config_yaml, config_yaml)) {
    in.fail("the checkpoint is of another configuration: " + first_difference(header.config_yaml, config_yaml));
  }
  header.step = in.u64();
  header.wall_seconds = in.f64();
  header.sim_state = in.string();
  learner.restore(in);
  recorder.restore(in);
  in.expect_done();
  return header;
}

}  // namespace tla
