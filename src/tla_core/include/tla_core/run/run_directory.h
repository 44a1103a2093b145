// A run's directory: config.yaml (the resolved config), the CSV files of its episodes and
// evaluations (run/run_recorder.h), weights/<agent>.bin (final), checkpoints/step_<N>/ (the
// weights at each evaluation) and resume/ (run/checkpoint_store.h).
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "tla_core/metrics/evaluation.h"
#include "tla_core/nn/mlp.h"

namespace tla {

// The normalised AUC of a run's training curve: the auc column of the last row of its
// progress.csv; NaN if there is none.
double run_auc(const std::string& run_dir);

class RunDirectory {
 public:
  // Creates the directory (and parents); throws InvalidInput if it cannot.
  explicit RunDirectory(std::string path);
  const std::string& path() const { return path_; }
  // Each replaces its file whole (common/durable_file.h): a reader finds the old file or the new
  // one. Throws InvalidInput naming the path if the file cannot be written.
  void write_config(const std::string& yaml) const;
  // A text file of the run, e.g. final_evaluation.txt.
  void write_text(const std::string& name, const std::string& text) const;
  void save_weights(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate, const std::string& subdir) const;
  std::string weights_path(const std::string& subdir, const std::string& agent) const;

 private:
  std::string path_;
};

// One CSV file of a run, written a row at a time and flushed after each row.
class CsvFile {
 public:
  CsvFile(std::string path, std::string header);
  // The first row this object writes replaces the file's rows: a new run in an old directory
  // would otherwise splice two curves into one.
  void append(const std::string& row);
  // The file becomes the header and these rows (written durably); appends go on after them.
  void rewrite(const std::vector<std::string>& rows);
  // Flushes what was appended to the disk.
  void sync();

 private:
  std::string path_;
  std::string header_;
  std::ofstream out_;
};

}  // namespace tla
