#include "tla_core/deploy/observation_adapter.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "tla_core/common/error.h"
#include "tla_core/envs/inverted_pendulum.h"
#include "tla_core/envs/pendulum.h"

namespace tla {
namespace {

const char* kJoints = R"(
source: joint_state
entries:
  - {joint: slider, field: position}
  - {joint: hinge, field: position}
  - {joint: slider, field: velocity, scale: 0.5}
  - {joint: hinge, field: velocity, offset: 1.0}
)";

// Throws an InvalidInput whose message starts with `field`.
void expect_refused(const std::function<void()>& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind(field, 0), 0u) << e.what();
  }
}

}  // namespace

TEST(ObservationAdapter, TakesTheJointsFieldsInTheEntriesOrderScaled) {
  const ObservationAdapter adapter = ObservationAdapter::from_yaml_text(kJoints, 4);
  EXPECT_EQ(adapter.source(), ObservationAdapter::Source::kJointState);
  // The message names the joints in another order, and has one more.
  const Vector obs = adapter.from_joint_state({"hinge", "wheel", "slider"}, {0.2, 9.0, -0.1}, {3.0, 9.0, 4.0}, {});
  ASSERT_EQ(obs.size(), 4);
  EXPECT_FLOAT_EQ(obs[0], -0.1f);
  EXPECT_FLOAT_EQ(obs[1], 0.2f);
  EXPECT_FLOAT_EQ(obs[2], 2.0f);  // 0.5 × 4
  EXPECT_FLOAT_EQ(obs[3], 4.0f);  // 3 + 1
}

TEST(ObservationAdapter, TakesArrayEntriesByIndex) {
  const ObservationAdapter adapter =
      ObservationAdapter::from_yaml_text("source: array\nentries: [{index: 2}, {index: 0, scale: -1}]", 2);
  const Vector obs = adapter.from_array({1.5, 7.0, 0.25});
  EXPECT_FLOAT_EQ(obs[0], 0.25f);
  EXPECT_FLOAT_EQ(obs[1], -1.5f);
  expect_refused([&] { adapter.from_array({1.0, 2.0}); }, "data: expected at least 3 values, got 2");
  expect_refused([&] { adapter.from_joint_state({"a"}, {1.0}, {}, {}); }, "observation: expected a Float64MultiArray");
}

TEST(ObservationAdapter, RefusesAMessageMissingAJointOrAValueOrNotFinite) {
  const ObservationAdapter adapter = ObservationAdapter::from_yaml_text(kJoints, 4);
  expect_refused([&] { adapter.from_joint_state({"slider"}, {0.1}, {0.2}, {}); }, "name: expected joint 'hinge'");
  expect_refused([&] { adapter.from_joint_state({"slider", "hinge"}, {0.1, 0.2}, {0.3}, {}); }, "velocity: expected 2");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_refused([&] { adapter.from_joint_state({"slider", "hinge"}, {0.1, nan}, {0.3, 0.4}, {}); },
                 "position of joint 'hinge': expected a finite number");
}

TEST(ObservationAdapter, RefusesABadAdapterByTheKeyAtFault) {
  expect_refused([] { ObservationAdapter::from_yaml_text(kJoints, 3); }, "entries: expected 3");
  expect_refused([] { ObservationAdapter::from_yaml_text("source: can\nentries: []", 0); }, "source: expected joint_state or array");
  expect_refused([] { ObservationAdapter::from_yaml_text("entries: [{joint: a, field: torque}]", 1); }, "entries[0].field");
  expect_refused([] { ObservationAdapter::from_yaml_text("entries: [{field: position}]", 1); }, "entries[0].joint");
  expect_refused([] { ObservationAdapter::from_yaml_text("source: array\nentries: [{index: -1}]", 1); }, "entries[0].index");
  expect_refused([] { ObservationAdapter::from_yaml_text("entries: [{joint: a, scale: x}]", 1); }, "entries[0].scale");
  expect_refused([] { ObservationAdapter::from_yaml_text("entries: [{joint: a, function: tan}]", 1); }, "entries[0].function");
  expect_refused([] { ObservationAdapter::from_yaml_text("entries: [{joint: a, offset: .inf}]", 1); }, "entries[0].offset");
  expect_refused([] { ObservationAdapter::from_yaml_text("[1, 2]", 1); }, "observation adapter: expected a mapping");
  expect_refused([] { ObservationAdapter::from_yaml_file("/nonexistent/adapter.yaml", 1); }, "observation adapter: cannot read");
}

// An env's joints (what the sim's robot mode publishes) through the adapter a user would write
// give back the very observation the controller was trained on.
Vector through_adapter(const ObservationAdapter& adapter, const std::vector<JointReading>& joints) {
  std::vector<std::string> names;
  std::vector<double> position, velocity;
  for (const auto& joint : joints) {
    names.push_back(joint.name);
    position.push_back(joint.position);
    velocity.push_back(joint.velocity);
  }
  return adapter.from_joint_state(names, position, velocity, {});
}

TEST(ObservationAdapter, RebuildsPendulumsObservationFromItsHingeWithCosAndSin) {
  const ObservationAdapter adapter = ObservationAdapter::from_yaml_text(R"(
entries:
  - {joint: hinge, field: position, function: cos}
  - {joint: hinge, field: position, function: sin}
  - {joint: hinge, field: velocity}
)", 3);
  Pendulum env;
  Vector obs = env.reset(3);
  for (int step = 0; step < 20; ++step) {
    ASSERT_EQ(through_adapter(adapter, env.joints()), obs) << "step " << step;
    obs = env.step(Vector::Constant(1, 1.5f)).observation;
  }
}

TEST(ObservationAdapter, RebuildsInvertedPendulumsObservationFromItsJoints) {
  const ObservationAdapter adapter = ObservationAdapter::from_yaml_text(R"(
entries:
  - {joint: slider, field: position}
  - {joint: hinge, field: position}
  - {joint: slider, field: velocity}
  - {joint: hinge, field: velocity}
)", 4);
  InvertedPendulum env;
  Vector obs = env.reset(5);
  for (int step = 0; step < 20; ++step) {
    ASSERT_EQ(through_adapter(adapter, env.joints()), obs) << "step " << step;
    obs = env.step(Vector::Constant(1, 0.3f)).observation;
  }
}

}  // namespace tla
