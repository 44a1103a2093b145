// Conversions between tla_msgs messages and the core's plain structs. Incoming messages are
// checked here: a wrong dimension or a non-finite value throws tla::InvalidInput naming the field.
#pragma once

#include <tla_msgs/Action.h>
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/LearnerStatus.h>
#include <tla_msgs/Observation.h>
#include <tla_msgs/PolicyWeights.h>
#include <tla_msgs/Transition.h>

#include <optional>
#include <string>
#include <vector>

#include "tla_core/common/observation.h"
#include "tla_core/metrics/episode_metrics.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/run/learner_run.h"

namespace tla_ros {

tla::Vector to_vector(const std::vector<float>& values);
std::vector<float> to_floats(const tla::Vector& v);
// Throws InvalidInput unless values has `expected` finite entries.
tla::Vector checked_vector(const std::vector<float>& values, int expected, const std::string& field);

tla_msgs::Observation to_msg(const tla::Observation& obs);
// Checks the state size; the mode must be one of the known values.
tla::Observation from_msg(const tla_msgs::Observation& msg, int state_dim);
// from_msg for a node's subscriber: a rejected observation is logged as an ERROR naming the
// node and the field, and gives nothing.
std::optional<tla::Observation> accepted_observation(const tla_msgs::Observation& msg, int state_dim,
                                                     const char* node);

tla_msgs::Action to_msg(const tla::ExecutedAction& action, std::uint64_t policy_version);
tla::ExecutedAction from_msg(const tla_msgs::Action& msg, int action_dim);

tla_msgs::Transition to_msg(const tla::StepRecord& record);
// Shape and finiteness are checked by the learner itself.
tla::StepRecord from_msg(const tla_msgs::Transition& msg);

tla_msgs::EpisodeStats to_msg(const tla::EpisodeSummary& summary);
tla::EpisodeSummary from_msg(const tla_msgs::EpisodeStats& msg);

// valid_through: the last version these weights stay current for (see PolicyWeights.msg).
tla_msgs::PolicyWeights to_msg(const tla::Mlp& network, const std::string& agent, std::uint64_t version,
                               std::uint64_t valid_through);
// The last version the weights are current for: valid_through, or version itself when
// valid_through is below it (a message that leaves the field at 0).
std::uint64_t current_through(const tla_msgs::PolicyWeights& msg);
// Throws InvalidInput unless the message would load into the network: the same layer sizes, as
// many parameters, all finite.
void check_weights(const tla_msgs::PolicyWeights& msg, const tla::Mlp& network);
// Loads the message into a network of the same shape; throws InvalidInput on a mismatch.
void load_weights(const tla_msgs::PolicyWeights& msg, tla::Mlp& network);

// The learner's status: its counts, losses and buffers, its version and the version the last
// transition's gate acted with, the newest checkpoint, whether the run is complete.
tla_msgs::LearnerStatus to_msg(const tla::LearnerRun& run, std::uint32_t generation, double updates_per_second);

}  // namespace tla_ros
