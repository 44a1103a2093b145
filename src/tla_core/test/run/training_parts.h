// Test support for the training modes' tests (sync_training_test, async_training_test): a run's
// parts as its LearnerRun owns them, in a fresh directory, and what the mode told the node.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tla_core/run/components.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/run/train_config.h"
#include "tla_core/run/training_context.h"
#include "tla_core/tla/learner.h"

namespace tla {

inline std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

struct TrainingParts {
  TrainingParts(const std::string& name, const TrainConfig& run_config)
      : dir(fresh_dir(name)), config(run_config), learner(make_learner(config)), journal(config, dir) {
    events.info = [](const std::string&) {};
    events.warn = [](const std::string&) {};
    events.error = [this](const std::string& line) { errors.push_back(line); };
    events.send_weights = [this](const NetworkUse& wanted) { sent.push_back(wanted); };
    events.checkpoint_waits = [](const std::string&) {};
    events.completed = [] {};
  }
  TrainingParts(const TrainingParts&) = delete;
  TrainingParts& operator=(const TrainingParts&) = delete;
  ~TrainingParts() { std::filesystem::remove_all(dir); }

  TrainingContext context(CheckpointStageHook hook = {}) {
    return TrainingContext{config, *learner, journal, events, [] { return 0.0; }, std::move(hook)};
  }

  std::string dir;
  TrainConfig config;
  std::unique_ptr<Learner> learner;
  RunJournal journal;
  RunEvents events;
  std::vector<std::string> errors;
  std::vector<NetworkUse> sent;
};

}  // namespace tla
