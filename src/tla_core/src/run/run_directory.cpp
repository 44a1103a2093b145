#include "tla_core/run/run_directory.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"
#include "tla_core/nn/network_file.h"

namespace tla {

RunDirectory::RunDirectory(std::string path) : path_(std::move(path)) {
  std::error_code error;
  std::filesystem::create_directories(path_, error);
  if (error) throw InvalidInput("run_dir: cannot create '" + path_ + "': " + error.message());
}

void RunDirectory::write_config(const std::string& yaml) const { write_text("config.yaml", yaml); }

// Whole or not at all: a run killed while it rewrites config.yaml (every resume does) must still
// resume, and a campaign must never copy half a file.
void RunDirectory::write_text(const std::string& name, const std::string& text) const {
  write_file_durably(path_ + "/" + name, text);
}

CsvFile::CsvFile(std::string path, std::string header) : path_(std::move(path)), header_(std::move(header)) {}

void CsvFile::append(const std::string& row) {
  if (!out_.is_open()) {
    out_.open(path_, std::ios::trunc);
    out_ << header_;
  }
  out_ << row;
  out_.flush();
  if (!out_) throw InvalidInput("cannot write '" + path_ + "'");
}

void CsvFile::rewrite(const std::vector<std::string>& rows) {
  std::string text = header_;
  for (const std::string& row : rows) text += row;
  if (out_.is_open()) out_.close();
  write_file_durably(path_, text);
  out_.open(path_, std::ios::app);
  if (!out_) throw InvalidInput("cannot append to '" + path_ + "'");
}

void CsvFile::sync() {
  if (out_.is_open()) sync_file(path_);
}

std::string RunDirectory::weights_path(const std::string& subdir, const std::string& agent) const {
  return path_ + "/" + subdir + "/" + agent + ".bin";
}

void RunDirectory::save_weights(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate,
                                const std::string& subdir) const {
  std::filesystem::create_directories(path_ + "/" + subdir);
  save_network(slow_actor, weights_path(subdir, "slow"));
  save_network(fast_actor, weights_path(subdir, "fast"));
  save_network(gate, weights_path(subdir, "gate"));
}

double run_auc(const std::string& run_dir) {
  std::ifstream in(run_dir + "/progress.csv");
  std::string header;
  if (!std::getline(in, header)) return std::nan("");
  int column = -1;
  {
    std::istringstream names(header);
    std::string name;
    for (int i = 0; std::getline(names, name, ','); ++i) {
      if (name == "auc") column = i;
    }
  }
  if (column < 0) return std::nan("");
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  std::istringstream fields(last);
  std::string field;
  for (int i = 0; std::getline(fields, field, ','); ++i) {
    if (i == column) {
      try {
        return std::stod(field);
      } catch (const std::exception&) {
        return std::nan("");
      }
    }
  }
  return std::nan("");
}

}  // namespace tla
