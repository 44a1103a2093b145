// The checkpoints a run resumes from, in <run dir>/resume/:
//   step_<N>/state.bin    everything of the run at training step N but the replay buffers
//   step_<N>/MANIFEST     every file the checkpoint needs, with its size and CRC-32, and its own
//   replay/<buffer>_<first>_<last>.seg   the transitions with add indices [first, last)
// A checkpoint writes only the transitions added since the one before (its MANIFEST lists the
// older segments it shares), so a checkpoint of a long run costs the new transitions, not the
// whole buffer. Every file is written durably (common/durable_file.h) and MANIFEST last: a crash
// at any point leaves the previous checkpoint whole. The newest two are kept.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tla_core/replay/replay_buffer.h"

namespace tla {

// A replay segment of a checkpoint: buffer `buffer`'s transitions with add indices [first, last).
struct ReplaySegment {
  std::string buffer;
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t size = 0;  // bytes of the file
  std::uint32_t crc = 0;
  std::string path() const;  // relative to resume/
};

struct Checkpoint {
  std::uint64_t step = 0;
  std::string state;                       // state.bin's bytes
  std::vector<ReplaySegment> segments;     // in add order per buffer
};

class CheckpointStore {
 public:
  using Log = std::function<void(const std::string&)>;
  // Called between the stages of a write ("replay": segments written, "state": state.bin
  // written, MANIFEST not yet), so a fault-injection test can end the process there.
  using StageHook = std::function<void(const char* stage)>;

  explicit CheckpointStore(const std::string& run_dir, int keep = 2);

  // Writes the checkpoint of training step `step`: state, and each buffer's transitions added
  // since the last checkpoint this store wrote or loaded. Then removes all but the newest
  // `keep` checkpoints and the segments none of them needs. Throws InvalidInput on a write error.
  void write(std::uint64_t step, const std::string& state, const std::vector<NamedBuffer>& buffers,
             const StageHook& hook = nullptr);
  // The newest checkpoint whose every file is whole (sizes and checksums), or none. Each one
  // skipped is logged with the file that failed; newer damaged ones are removed so the run goes
  // on from the one it resumes. The store then writes increments on top of the one returned.
  std::optional<Checkpoint> load_latest(const Log& log);
  // Fills empty buffers with a loaded checkpoint's transitions. Throws InvalidInput naming the
  // segment if one is damaged or a buffer's transitions are not all there.
  void restore_replay(const Checkpoint& checkpoint, const std::vector<NamedBuffer>& buffers) const;

  const std::string& directory() const { return dir_; }
  // Steps of the checkpoints on disk with a MANIFEST, newest first (whole or not).
  std::vector<std::uint64_t> steps_on_disk() const;

 private:
  std::optional<Checkpoint> load(std::uint64_t step) const;
  void prune() const;

  std::string dir_;
  int keep_;
  std::vector<ReplaySegment> segments_;  // the last checkpoint's, written or loaded
};

}  // namespace tla
