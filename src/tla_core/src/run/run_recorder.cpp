#include "tla_core/run/run_recorder.h"

#include <cstdio>

#include "tla_core/common/archive.h"

namespace tla {
namespace {

constexpr const char* kEpisodesHeader =
    "episode,evaluation,total_steps,return,length,decisions,slow_steps,fast_steps,action_repetition,jerk,macs,"
    "terminal,truncated\n";
constexpr const char* kTimingHeader = "total_steps,wall_seconds\n";

std::string episode_row(const EpisodeSummary& e) {
  char line[512];
  // %.17g keeps every bit of the doubles, so two runs can be compared exactly.
  std::snprintf(line, sizeof(line), "%llu,%d,%llu,%.17g,%d,%d,%d,%d,%.17g,%.17g,%llu,%d,%d\n",
                static_cast<unsigned long long>(e.episode), e.evaluation ? 1 : 0,
                static_cast<unsigned long long>(e.total_steps), e.episode_return, e.length, e.decisions, e.slow_steps,
                e.fast_steps, e.action_repetition, e.jerk, static_cast<unsigned long long>(e.macs), e.terminal ? 1 : 0,
                e.truncated ? 1 : 0);
  return line;
}

std::string timing_row(std::uint64_t total_steps, double wall_seconds) {
  char line[64];
  std::snprintf(line, sizeof(line), "%llu,%.2f\n", static_cast<unsigned long long>(total_steps), wall_seconds);
  return line;
}

void save_episode(const EpisodeSummary& e, ArchiveWriter& out) {
  out.u64(e.episode);
  out.boolean(e.evaluation);
  out.u64(e.total_steps);
  out.f64(e.episode_return);
  for (const int count : {e.length, e.decisions, e.slow_steps, e.fast_steps}) out.i64(count);
  out.f64(e.action_repetition);
  out.f64(e.jerk);
  out.u64(e.macs);
  out.boolean(e.terminal);
  out.boolean(e.truncated);
}

EpisodeSummary restore_episode(ArchiveReader& in) {
  EpisodeSummary e;
  e.episode = in.u64();
  e.evaluation = in.boolean();
  e.total_steps = in.u64();
  e.episode_return = in.f64();
  for (int* count : {&e.length, &e.decisions, &e.slow_steps, &e.fast_steps}) *count = static_cast<int>(in.i64());
  e.action_repetition = in.f64();
  e.jerk = in.f64();
  e.macs = in.u64();
  e.terminal = in.boolean();
  e.truncated = in.boolean();
  return e;
}

}  // namespace

RunRecorder::RunRecorder(int eval_episodes, ReturnRange range, const std::string& run_dir)
    : eval_episodes_(eval_episodes), range_(range), evaluations_(eval_episodes, range) {
  if (!run_dir.empty()) {
    files_ = std::make_unique<Files>(Files{CsvFile(run_dir + "/episodes.csv", kEpisodesHeader),
                                           CsvFile(run_dir + "/progress.csv", csv_header()),
                                           CsvFile(run_dir + "/timing.csv", kTimingHeader)});
  }
}

bool RunRecorder::add(const EpisodeSummary& episode, double wall_seconds) {
  episodes_.push_back(episode);
  if (files_) files_->episodes.append(episode_row(episode));
  if (!evaluations_.add(episode)) return false;
  evaluation_walls_.push_back(wall_seconds);
  if (files_) {
    files_->progress.append(csv_row(evaluations_.result()));
    files_->timing.append(timing_row(evaluations_.result().total_steps, wall_seconds));
  }
  return true;
}

void RunRecorder::sync() {
  if (!files_) return;
  files_->episodes.sync();
  files_->progress.sync();
  files_->timing.sync();
}

void RunRecorder::save(ArchiveWriter& out) const {
  out.tag("run recorder");
  out.u64(episodes_.size());
  for (const EpisodeSummary& e : episodes_) save_episode(e, out);
  out.u64(evaluation_walls_.size());
  for (const double wall : evaluation_walls_) out.f64(wall);
}

void RunRecorder::restore(ArchiveReader& in) {
  in.expect("run recorder");
  const std::uint64_t episodes = in.u64();
  std::vector<EpisodeSummary> restored;
  for (std::uint64_t i = 0; i < episodes; ++i) restored.push_back(restore_episode(in));
  const std::uint64_t walls = in.u64();
  std::vector<double> restored_walls;
  for (std::uint64_t i = 0; i < walls; ++i) restored_walls.push_back(in.f64());

  // The evaluations follow from the episodes, as they did the first time.
  EvaluationCollector evaluations(eval_episodes_, range_);
  std::vector<std::string> episode_rows, progress_rows, timing_rows;
  for (const EpisodeSummary& e : restored) {
    episode_rows.push_back(episode_row(e));
    if (!evaluations.add(e)) continue;
    const std::size_t index = progress_rows.size();
    if (index >= restored_walls.size()) in.fail("run recorder: more evaluations than wall times");
    progress_rows.push_back(csv_row(evaluations.result()));
    timing_rows.push_back(timing_row(evaluations.result().total_steps, restored_walls[index]));
  }
  if (progress_rows.size() != restored_walls.size()) in.fail("run recorder: fewer evaluations than wall times");
  if (files_) {
    files_->episodes.rewrite(episode_rows);
    files_->progress.rewrite(progress_rows);
    files_->timing.rewrite(timing_rows);
  }
  evaluations_ = evaluations;
  episodes_ = std::move(restored);
  evaluation_walls_ = std::move(restored_walls);
}

}  // namespace tla
