#include "tla_core/deploy/observation_adapter.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "tla_core/common/error.h"

namespace tla {

namespace {

const char* field_name(ObservationAdapter::Field field) {
  switch (field) {
    case ObservationAdapter::Field::kPosition:
      return "position";
    case ObservationAdapter::Field::kVelocity:
      return "velocity";
    case ObservationAdapter::Field::kEffort:
      return "effort";
  }
  return "?";
}

double real(const YAML::Node& node, const std::string& key, double fallback) {
  if (!node) return fallback;
  try {
    const double value = node.as<double>();
    if (!std::isfinite(value)) throw InvalidInput(key + ": expected a finite number");
    return value;
  } catch (const YAML::Exception&) {
    throw InvalidInput(key + ": expected a number, got '" + node.as<std::string>("") + "'");
  }
}

// One of `choices` by name (the first when the key is absent); InvalidInput names the key and
// lists them otherwise.
template <typename Value>
Value choice(const YAML::Node& node, const std::string& key, const std::vector<std::pair<std::string, Value>>& choices) {
  const std::string name = node ? node.as<std::string>("") : choices.front().first;
  for (const auto& [known, value] : choices) {
    if (name == known) return value;
  }
  std::string expected;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    expected += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  throw InvalidInput(key + ": expected " + expected + ", got '" + name + "'");
}

}  // namespace

ObservationAdapter ObservationAdapter::from_yaml_text(const std::string& text, int state_dim) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(std::string("observation adapter: not YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InvalidInput("observation adapter: expected a mapping with source and entries");
  ObservationAdapter adapter;
  const std::string source = root["source"] ? root["source"].as<std::string>("") : "joint_state";
  if (source == "joint_state") {
    adapter.source_ = Source::kJointState;
  } else if (source == "array") {
    adapter.source_ = Source::kArray;
  } else {
    throw InvalidInput("source: expected joint_state or array, got '" + source + "'");
  }
  const YAML::Node entries = root["entries"];
  if (!entries || !entries.IsSequence()) throw InvalidInput("entries: expected a list, one per observation entry");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const YAML::Node node = entries[i];
    const std::string at = "entries[" + std::to_string(i) + "]";
    if (!node.IsMap()) throw InvalidInput(at + ": expected a mapping");
    Entry entry;
    if (adapter.source_ == Source::kJointState) {
      entry.joint = node["joint"] ? node["joint"].as<std::string>("") : "";
      if (entry.joint.empty()) throw InvalidInput(at + ".joint: expected a joint name");
      entry.field = choice<Field>(node["field"], at + ".field",
                           {{"position", Field::kPosition}, {"velocity", Field::kVelocity}, {"effort", Field::kEffort}});
    } else {
      const double index = real(node["index"], at + ".index", -1.0);
      if (index < 0 || index != std::floor(index)) throw InvalidInput(at + ".index: expected an integer >= 0");
      entry.index = static_cast<int>(index);
    }
    entry.function = choice<Function>(node["function"], at + ".function",
                            {{"identity", Function::kIdentity}, {"cos", Function::kCos}, {"sin", Function::kSin}});
    entry.scale = real(node["scale"], at + ".scale", 1.0);
    entry.offset = real(node["offset"], at + ".offset", 0.0);
    adapter.entries_.push_back(entry);
  }
  if (adapter.size() != state_dim) {
    throw InvalidInput("entries: expected " + std::to_string(state_dim) + " (the controller's observation size), got " +
                       std::to_string(adapter.size()));
  }
  return adapter;
}

ObservationAdapter ObservationAdapter::from_yaml_file(const std::string& path, int state_dim) {
  std::ifstream in(path);
  if (!in) throw InvalidInput("observation adapter: cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return from_yaml_text(text.str(), state_dim);
}

float ObservationAdapter::scaled(const Entry& entry, double raw, const std::string& what) {
  if (!std::isfinite(raw)) throw InvalidInput(what + ": expected a finite number");
  const double value = entry.function == Function::kCos ? std::cos(raw) : entry.function == Function::kSin ? std::sin(raw) : raw;
  return static_cast<float>(entry.scale * value + entry.offset);
}

Vector ObservationAdapter::from_joint_state(const std::vector<std::string>& names, const std::vector<double>& position,
                                            const std::vector<double>& velocity,
                                            const std::vector<double>& effort) const {
  if (source_ != Source::kJointState) throw InvalidInput("observation: expected a Float64MultiArray (source: array)");
  Vector out(size());
  for (int i = 0; i < size(); ++i) {
    const Entry& entry = entries_[static_cast<std::size_t>(i)];
    const auto found = std::find(names.begin(), names.end(), entry.joint);
    if (found == names.end()) throw InvalidInput("name: expected joint '" + entry.joint + "' in the JointState");
    const auto at = static_cast<std::size_t>(found - names.begin());
    const std::vector<double>& values =
        entry.field == Field::kPosition ? position : entry.field == Field::kVelocity ? velocity : effort;
    const std::string what = std::string(field_name(entry.field)) + " of joint '" + entry.joint + "'";
    if (at >= values.size()) {
      throw InvalidInput(std::string(field_name(entry.field)) + ": expected " + std::to_string(names.size()) +
                         " values (one per name), got " + std::to_string(values.size()));
    }
    out[i] = scaled(entry, values[at], what);
  }
  return out;
}

Vector ObservationAdapter::from_array(const std::vector<double>& data) const {
  if (source_ != Source::kArray) throw InvalidInput("observation: expected a JointState (source: joint_state)");
  Vector out(size());
  for (int i = 0; i < size(); ++i) {
    const Entry& entry = entries_[static_cast<std::size_t>(i)];
    if (static_cast<std::size_t>(entry.index) >= data.size()) {
      throw InvalidInput("data: expected at least " + std::to_string(entry.index + 1) + " values, got " +
                         std::to_string(data.size()));
    }
    out[i] = scaled(entry, data[static_cast<std::size_t>(entry.index)], "data[" + std::to_string(entry.index) + "]");
  }
  return out;
}

}  // namespace tla
