// A run's directory: config.yaml (the resolved config), progress.csv (one row per
// evaluation), episodes.csv (one row per episode), weights/<agent>.bin (final) and checkpoints.
#pragma once

#include <fstream>
#include <string>

#include "tla_core/metrics/evaluation.h"
#include "tla_core/nn/mlp.h"

namespace tla {

// Network files: "TLAW1" header line, then layer sizes, output activation and scale, then the
// float32 parameters in the PolicyWeights layout.
void save_network(const Mlp& network, const std::string& path);
Mlp load_network(const std::string& path);
// The normalised AUC of a run's training curve: the auc column of the last row of its
// progress.csv; NaN if there is none.
double run_auc(const std::string& run_dir);

class RunDirectory {
 public:
  // Creates the directory (and parents); throws InvalidInput if it cannot.
  explicit RunDirectory(std::string path);
  const std::string& path() const { return path_; }
  void write_config(const std::string& yaml) const;
  // Writes (replaces) a text file of the run, e.g. final_evaluation.txt.
  void write_text(const std::string& name, const std::string& text) const;
  // Appends a row to progress.csv; the first row of this RunDirectory replaces the file's rows.
  void append_progress(const EvaluationResult& result, double wall_seconds);
  // Appends a row to episodes.csv (every training and evaluation episode); as progress.csv.
  void append_episode(const EpisodeSummary& episode);
  void save_weights(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate, const std::string& subdir) const;
  std::string weights_path(const std::string& subdir, const std::string& agent) const;

 private:
  std::string path_;
  std::ofstream progress_;
  std::ofstream episodes_;
};

}  // namespace tla
