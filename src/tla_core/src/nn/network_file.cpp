#include "tla_core/nn/network_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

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

}  // namespace tla
