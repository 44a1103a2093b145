#include "tla_core/run/run_directory.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"

namespace tla {

void save_network(const Mlp& network, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InvalidInput("weights: cannot write '" + tmp + "'");
    out << "TLAW1";
    for (const int size : network.layer_sizes()) out << ' ' << size;
    out << " | " << to_string(network.output_activation()) << ' ' << network.output_scale() << '\n';
    const std::vector<float> params = network.parameters();
    out.write(reinterpret_cast<const char*>(params.data()), static_cast<std::streamsize>(params.size() * sizeof(float)));
    if (!out) throw InvalidInput("weights: failed writing '" + tmp + "'");
  }
  // Rename so a reader never sees half a file.
  std::filesystem::rename(tmp, path);
}

Mlp load_network(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("weights: cannot read '" + path + "'");
  std::string header;
  std::getline(in, header);
  std::istringstream fields(header);
  std::string magic;
  fields >> magic;
  if (magic != "TLAW1") throw InvalidInput("weights '" + path + "': not a TLAW1 network file");
  std::vector<int> sizes;
  std::string item;
  while (fields >> item && item != "|") sizes.push_back(std::stoi(item));
  std::string output;
  float scale = 1.0f;
  fields >> output >> scale;
  Mlp network(sizes, output_activation_from_string(output), scale);
  std::vector<float> params(network.parameter_count());
  in.read(reinterpret_cast<char*>(params.data()), static_cast<std::streamsize>(params.size() * sizeof(float)));
  if (!in) throw InvalidInput("weights '" + path + "': truncated parameter data");
  network.set_parameters(params.data(), params.size());
  return network;
}

RunDirectory::RunDirectory(std::string path) : path_(std::move(path)) {
  std::error_code error;
  std::filesystem::create_directories(path_, error);
  if (error) throw InvalidInput("run_dir: cannot create '" + path_ + "': " + error.message());
}

void RunDirectory::write_config(const std::string& yaml) const {
  std::ofstream out(path_ + "/config.yaml");
  out << yaml;
}

void RunDirectory::write_text(const std::string& name, const std::string& text) const {
  std::ofstream out(path_ + "/" + name);
  out << text;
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
