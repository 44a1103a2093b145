// What a run records of its episodes, for the in-process trainer and the learner node alike:
// episodes.csv (every training and evaluation episode), progress.csv (one row per evaluation),
// timing.csv (the wall time at each evaluation) and the evaluation history. Everything but the
// wall times follows from the episodes, so a checkpoint holds the episodes and a resumed run
// rewrites the files to what they held at the checkpoint.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/run_directory.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

class RunRecorder {
 public:
  // run_dir empty: keeps the episodes and evaluations in memory only.
  RunRecorder(int eval_episodes, ReturnRange range, const std::string& run_dir);

  // Records an episode; true when it completed an evaluation (then last_evaluation() is it).
  bool add(const EpisodeSummary& episode, double wall_seconds);
  const EvaluationResult& last_evaluation() const { return evaluations_.result(); }
  const std::vector<EvaluationResult>& evaluations() const { return evaluations_.history(); }
  const std::vector<EpisodeSummary>& episodes() const { return episodes_; }
  // Flushes the CSV files to the disk (before a checkpoint that counts on them).
  void sync();

  void save(ArchiveWriter& out) const;
  // On a recorder just built: the episodes and wall times save wrote, and the files rewritten to them.
  void restore(ArchiveReader& in);

 private:
  struct Files {
    CsvFile episodes;
    CsvFile progress;
    CsvFile timing;
  };
  int eval_episodes_;
  ReturnRange range_;
  EvaluationCollector evaluations_;
  std::vector<EpisodeSummary> episodes_;
  std::vector<double> evaluation_walls_;  // wall seconds at each evaluation
  std::unique_ptr<Files> files_;
};

}  // namespace tla
