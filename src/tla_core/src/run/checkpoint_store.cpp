#include "tla_core/run/checkpoint_store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "tla_core/common/archive.h"
#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

constexpr const char* kManifestMagic = "tla checkpoint 1";
constexpr const char* kSegmentTag = "tla replay segment 1";

std::string step_dir_name(std::uint64_t step) { return "step_" + std::to_string(step); }

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "%08x", value);
  return text;
}

// The step of a directory named step_<N>, or none.
std::optional<std::uint64_t> step_of(const std::string& name) {
  if (name.rfind("step_", 0) != 0 || name.size() == 5) return std::nullopt;
  std::uint64_t step = 0;
  for (std::size_t i = 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return std::nullopt;
    step = step * 10 + static_cast<std::uint64_t>(name[i] - '0');
  }
  return step;
}

struct Manifest {
  std::uint64_t step = 0;
  std::uint64_t state_size = 0;
  std::uint32_t state_crc = 0;
  std::vector<ReplaySegment> segments;
};

std::string format_manifest(const Manifest& m) {
  std::ostringstream text;
  text << kManifestMagic << '\n' << "step " << m.step << '\n' << "state state.bin " << m.state_size << ' '
       << hex(m.state_crc) << '\n';
  for (const ReplaySegment& s : m.segments) {
    text << "segment " << s.buffer << ' ' << s.first << ' ' << s.last << ' ' << s.size << ' ' << hex(s.crc) << '\n';
  }
  std::string body = text.str();
  return body + "crc " + hex(crc32_of(body)) + '\n';
}

// Throws InvalidInput naming what is wrong.
Manifest parse_manifest(const std::string& text, const std::string& path) {
  const auto bad = [&](const std::string& what) -> InvalidInput { return InvalidInput(path + ": " + what); };
  const std::size_t crc_at = text.rfind("crc ");
  if (crc_at == std::string::npos || (crc_at > 0 && text[crc_at - 1] != '\n')) throw bad("no checksum line (truncated?)");
  std::uint32_t stored = 0;
  if (std::sscanf(text.c_str() + crc_at, "crc %x", &stored) != 1) throw bad("unreadable checksum line");
  if (crc32_of(std::string_view(text).substr(0, crc_at)) != stored) throw bad("checksum mismatch");
  std::istringstream lines(text.substr(0, crc_at));
  std::string line;
  if (!std::getline(lines, line) || line != kManifestMagic) throw bad("not a checkpoint manifest");
  Manifest m;
  bool has_step = false, has_state = false;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "step") {
      has_step = static_cast<bool>(fields >> m.step);
    } else if (kind == "state") {
      std::string name, crc;
      has_state = static_cast<bool>(fields >> name >> m.state_size >> crc);
      m.state_crc = static_cast<std::uint32_t>(std::stoul(crc, nullptr, 16));
    } else if (kind == "segment") {
      ReplaySegment s;
      std::string crc;
      if (!(fields >> s.buffer >> s.first >> s.last >> s.size >> crc)) throw bad("unreadable line '" + line + "'");
      s.crc = static_cast<std::uint32_t>(std::stoul(crc, nullptr, 16));
      m.segments.push_back(s);
    } else {
      throw bad("unknown line '" + line + "'");
    }
  }
  if (!has_step || !has_state) throw bad("missing step or state line");
  return m;
}

// The file's bytes if it has the size and checksum recorded for it; throws InvalidInput naming it.
std::string read_verified(const std::string& path, std::uint64_t size, std::uint32_t crc) {
  if (!fs::exists(path)) throw InvalidInput(path + ": missing");
  std::string bytes = read_file(path);
  if (bytes.size() != size) {
    throw InvalidInput(path + ": " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(size) +
                       " (truncated?)");
  }
  if (crc32_of(bytes) != crc) throw InvalidInput(path + ": checksum mismatch");
  return bytes;
}

}  // namespace

std::string ReplaySegment::path() const {
  return "replay/" + buffer + "_" + std::to_string(first) + "_" + std::to_string(last) + ".seg";
}

CheckpointStore::CheckpointStore(const std::string& run_dir, int keep) : dir_(run_dir + "/resume"), keep_(keep) {
  if (keep < 1) throw InvalidInput("checkpoints kept: expected >= 1, got " + std::to_string(keep));
}

void CheckpointStore::write(std::uint64_t step, const std::string& state, const std::vector<NamedBuffer>& buffers,
                            const StageHook& hook) {
  std::error_code error;
  fs::create_directories(dir_ + "/replay", error);
  fs::create_directories(dir_ + "/" + step_dir_name(step), error);
  if (error) throw InvalidInput("checkpoint: cannot create '" + dir_ + "': " + error.message());

  std::vector<ReplaySegment> segments;
  for (const NamedBuffer& named : buffers) {
    const ReplayBuffer& buffer = *named.buffer;
    const std::uint64_t added = buffer.added();
    const std::uint64_t live_from = added > buffer.capacity() ? added - buffer.capacity() : 0;
    std::uint64_t saved = 0;
    for (const ReplaySegment& s : segments_) {
      if (s.buffer != named.name) continue;
      saved = std::max(saved, s.last);
      // A segment every transition of which the ring has overwritten is needed no more.
      if (s.last > live_from) segments.push_back(s);
    }
    if (added <= saved) continue;
    ReplaySegment segment;
    segment.buffer = named.name;
    segment.first = std::max(saved, live_from);
    segment.last = added;
    ArchiveWriter out;
    out.tag(kSegmentTag);
    out.string(named.name);
    buffer.save_entries(segment.first, segment.last, out);
    segment.size = out.bytes().size();
    segment.crc = crc32_of(out.bytes());
    write_file_durably(dir_ + "/" + segment.path(), out.bytes());
    segments.push_back(segment);
  }
  if (hook) hook("replay");

  const std::string step_dir = dir_ + "/" + step_dir_name(step);
  write_file_durably(step_dir + "/state.bin", state);
  if (hook) hook("state");

  Manifest manifest;
  manifest.step = step;
  manifest.state_size = state.size();
  manifest.state_crc = crc32_of(state);
  manifest.segments = segments;
  write_file_durably(step_dir + "/MANIFEST", format_manifest(manifest));
  segments_ = std::move(segments);
  prune();
}

std::vector<std::uint64_t> CheckpointStore::steps_on_disk() const {
  std::vector<std::uint64_t> steps;
  std::error_code error;
  if (!fs::is_directory(dir_, error)) return steps;
  for (const auto& entry : fs::directory_iterator(dir_, error)) {
    const auto step = step_of(entry.path().filename().string());
    if (step && fs::exists(entry.path() / "MANIFEST")) steps.push_back(*step);
  }
  std::sort(steps.rbegin(), steps.rend());
  return steps;
}

std::optional<Checkpoint> CheckpointStore::load(std::uint64_t step) const {
  const std::string step_dir = dir_ + "/" + step_dir_name(step);
  const std::string manifest_path = step_dir + "/MANIFEST";
  const Manifest manifest = parse_manifest(read_file(manifest_path), manifest_path);
  if (manifest.step != step) {
    throw InvalidInput(manifest_path + ": names step " + std::to_string(manifest.step) + ", expected " +
                       std::to_string(step));
  }
  Checkpoint checkpoint;
  checkpoint.step = step;
  checkpoint.state = read_verified(step_dir + "/state.bin", manifest.state_size, manifest.state_crc);
  for (const ReplaySegment& s : manifest.segments) read_verified(dir_ + "/" + s.path(), s.size, s.crc);
  checkpoint.segments = manifest.segments;
  return checkpoint;
}

std::optional<Checkpoint> CheckpointStore::load_latest(const Log& log) {
  std::optional<Checkpoint> found;
  for (const std::uint64_t step : steps_on_disk()) {
    try {
      found = load(step);
      break;
    } catch (const std::exception& e) {  // InvalidInput, or a number std::stoul cannot read
      if (log) log(std::string("checkpoint ") + step_dir_name(step) + " skipped: " + e.what());
    }
  }
  // What is newer than the checkpoint resumed from (damaged, or a write the crash cut short) goes:
  // the run writes those steps again.
  std::error_code error;
  if (fs::is_directory(dir_, error)) {
    for (const auto& entry : fs::directory_iterator(dir_, error)) {
      const auto step = step_of(entry.path().filename().string());
      if (step && (!found || *step > found->step)) fs::remove_all(entry.path(), error);
    }
  }
  segments_ = found ? found->segments : std::vector<ReplaySegment>{};
  return found;
}

void CheckpointStore::restore_replay(const Checkpoint& checkpoint, const std::vector<NamedBuffer>& buffers) const {
  for (const ReplaySegment& s : checkpoint.segments) {
    const auto named = std::find_if(buffers.begin(), buffers.end(), [&](const NamedBuffer& b) { return b.name == s.buffer; });
    const std::string path = dir_ + "/" + s.path();
    if (named == buffers.end()) throw InvalidInput(path + ": no replay buffer named '" + s.buffer + "' in this run");
    const std::string bytes = read_verified(path, s.size, s.crc);
    ArchiveReader in(bytes, path);
    in.expect(kSegmentTag);
    if (in.string() != s.buffer) in.fail("holds another buffer's transitions");
    named->buffer->load_entries(in);
    in.expect_done();
  }
  for (const NamedBuffer& named : buffers) {
    if (!named.buffer->loaded_completely()) {
      throw InvalidInput(dir_ + "/" + step_dir_name(checkpoint.step) + ": the " + named.name +
                         " buffer's transitions are not all in its segments");
    }
  }
}

void CheckpointStore::prune() const {
  std::error_code error;
  const std::vector<std::uint64_t> steps = steps_on_disk();
  std::set<std::string> needed;
  for (const ReplaySegment& s : segments_) needed.insert(s.path());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string step_dir = dir_ + "/" + step_dir_name(steps[i]);
    if (static_cast<int>(i) >= keep_) {
      fs::remove_all(step_dir, error);
      continue;
    }
    try {
      const std::string path = step_dir + "/MANIFEST";
      for (const ReplaySegment& s : parse_manifest(read_file(path), path).segments) needed.insert(s.path());
    } catch (const std::exception&) {
      // A damaged manifest keeps nothing alive; load_latest skips that checkpoint.
    }
  }
  // Step directories without a MANIFEST are writes a crash cut short.
  for (const auto& entry : fs::directory_iterator(dir_, error)) {
    const auto step = step_of(entry.path().filename().string());
    if (step && !fs::exists(entry.path() / "MANIFEST")) fs::remove_all(entry.path(), error);
  }
  for (const auto& entry : fs::directory_iterator(dir_ + "/replay", error)) {
    const std::string relative = "replay/" + entry.path().filename().string();
    if (needed.count(relative) == 0) fs::remove(entry.path(), error);
  }
}

}  // namespace tla
