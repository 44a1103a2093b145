// How a robot's message becomes the observation a trained controller acts on (deploy.launch):
// which joints' fields of a sensor_msgs/JointState, or which entries of a
// std_msgs/Float64MultiArray, in which order, each as scale × f(value) + offset, where f is the
// identity or, for an angle the controller saw as its cosine and sine, cos or sin. From YAML:
//
//   source: joint_state          # or: array
//   entries:                     # one per observation entry, in the observation's order
//     - {joint: slider, field: position}
//     - {joint: hinge, field: velocity, scale: 0.5, offset: 0.1}
//     - {joint: hinge, field: position, function: cos}
//     - {index: 3}               # with source: array
//
// A value that is missing or not finite is refused with an InvalidInput naming it, and nothing
// is produced: the controller keeps waiting for a usable message.
#pragma once

#include <string>
#include <vector>

#include "tla_core/common/types.h"

namespace tla {

class ObservationAdapter {
 public:
  enum class Source { kJointState, kArray };
  enum class Field { kPosition, kVelocity, kEffort };
  enum class Function { kIdentity, kCos, kSin };

  // state_dim: the trained controller's; the entries must be that many. Throws InvalidInput
  // naming the bad key (entries[i].field, ...).
  static ObservationAdapter from_yaml_text(const std::string& text, int state_dim);
  static ObservationAdapter from_yaml_file(const std::string& path, int state_dim);

  Source source() const { return source_; }
  int size() const { return static_cast<int>(entries_.size()); }

  // A JointState's arrays, by joint name (velocity or effort may be empty when no entry reads them).
  Vector from_joint_state(const std::vector<std::string>& names, const std::vector<double>& position,
                          const std::vector<double>& velocity, const std::vector<double>& effort) const;
  Vector from_array(const std::vector<double>& data) const;

 private:
  struct Entry {
    std::string joint;  // joint_state sources
    Field field = Field::kPosition;
    int index = 0;  // array sources
    Function function = Function::kIdentity;
    double scale = 1.0;
    double offset = 0.0;
  };
  static float scaled(const Entry& entry, double raw, const std::string& what);

  Source source_ = Source::kJointState;
  std::vector<Entry> entries_;
};

}  // namespace tla
