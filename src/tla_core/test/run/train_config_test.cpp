#include "tla_core/run/train_config.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"

namespace tla {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TrainConfig, YamlThenOverrides) {
  TrainConfig c;
  c.load_yaml_text("slow_period: 4\nhidden: [64, 32]\nenergy_penalty: 0.5\nsync: false\n");
  c.apply_override("batch_size=32");
  c.apply_override("seed:=9");
  EXPECT_EQ(c.slow_period, 4);
  EXPECT_EQ(c.hidden, (std::vector<int>{64, 32}));
  EXPECT_DOUBLE_EQ(c.energy_penalty, 0.5);
  EXPECT_FALSE(c.sync);
  EXPECT_EQ(c.batch_size, 32);
  EXPECT_EQ(c.seed, 9u);
  // The resolved YAML reads back to the same config.
  TrainConfig back;
  back.load_yaml_text(c.to_yaml());
  EXPECT_EQ(back.to_yaml(), c.to_yaml());
}

TEST(TrainConfig, BadValuesNameTheKeyAndTheExpectation) {
  EXPECT_NE(error_of([] { resolve_config("", {"slow_period=0"}); }).find("slow_period: expected an integer >= 1, got 0"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"batch_size=-5"}); }).find("batch_size: expected an integer >= 1, got -5"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"env=Nope-v9"}); }).find("unknown environment 'Nope-v9'"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"seed=-1"}); }).find("seed: expected a non-negative integer"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"learning_rate=abc"}); }).find("learning_rate: expected a finite number"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"no_such_key=1"}); }).find("config key 'no_such_key' is unknown"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("/nonexistent.yaml", {}); }).find("cannot read"), std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"algo=ppo"}); }).find("algo: expected"), std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"env=Gridworld-Slalom"}); }).find("has 4 discrete actions"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"decision_budget=0"}); }).find("decision_budget: expected -1"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"zero_slow_action_in_gate=true"}); })
                .find("zero_slow_action_in_gate: expected false unless zero_slow_action_when_fast is true"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"eval_gate=half"}); })
                .find("eval_gate: expected learned, open or closed, got 'half'"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"algo=td3", "eval_gate=open"}); })
                .find("eval_gate: expected learned for algo td3"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("", {"algo=temporl", "eval_gate=closed"}); })
                .find("eval_gate: expected learned for algo temporl"),
            std::string::npos);
}

TEST(TrainConfig, TheGateStreamKeepsTheSlowActionItSawUnlessAsked) {
  const std::string hopper = std::string(TLA_CONFIG_DIR) + "/Hopper-v2.yaml";
  const RewardConfig campaign = resolve_config(hopper, {}).reward_config(1.0f);
  EXPECT_TRUE(campaign.zero_slow_action_when_fast);
  EXPECT_FALSE(campaign.zero_slow_action_in_gate);
  EXPECT_TRUE(resolve_config(hopper, {"zero_slow_action_in_gate=true"}).reward_config(1.0f).zero_slow_action_in_gate);
}

// Every env of the paper resolves with its own config file (the settings the paper used).
TEST(TrainConfig, EveryEnvHasAConfig) {
  for (const char* env : {"Pendulum-v1", "MountainCarContinuous-v0", "LunarLanderContinuous-v2", "InvertedPendulum-v2",
                          "InvertedDoublePendulum-v2", "Hopper-v2", "Walker2d-v2", "HalfCheetah-v2", "Ant-v2",
                          "Gridworld-Straight", "Gridworld-Slalom", "Gridworld-Combined"}) {
    const TrainConfig c = resolve_config(std::string(TLA_CONFIG_DIR) + "/" + env + ".yaml", {});
    EXPECT_EQ(c.env, env);
  }
  // The paper's unbounded MountainCar task: the same env without the decision budget.
  const TrainConfig unbounded = resolve_config(std::string(TLA_CONFIG_DIR) + "/MountainCarContinuous-v0-unbounded.yaml", {});
  EXPECT_EQ(unbounded.env, "MountainCarContinuous-v0");
  EXPECT_EQ(unbounded.decision_budget, -1);
  EXPECT_EQ(resolve_config(std::string(TLA_CONFIG_DIR) + "/LunarLanderContinuous-v2.yaml", {}).decision_budget, 70);
  EXPECT_EQ(resolve_config(std::string(TLA_CONFIG_DIR) + "/MountainCarContinuous-v0.yaml", {}).slow_period, 11);
  EXPECT_TRUE(resolve_config(std::string(TLA_CONFIG_DIR) + "/Ant-v2.yaml", {}).zero_slow_action_when_fast);
}

TEST(TrainConfig, SplitsOverrideText) {
  EXPECT_EQ(split_overrides(" a=1  b=[2,3];c=4 "), (std::vector<std::string>{"a=1", "b=[2,3]", "c=4"}));
}

// TempoRL's repeat network learns at Adam's default step, as in both original implementations;
// TLA's gate and every TD3 at learning_rate.
TEST(TrainConfig, TempoRlsRepeatNetworkLearnsAtAdamsDefault) {
  TrainConfig temporl;
  temporl.algo = Algorithm::kTempoRl;
  const LearnerConfig repeat = temporl.learner_config(2.0f);
  EXPECT_FLOAT_EQ(repeat.gate.learning_rate, 1e-3f);
  EXPECT_FLOAT_EQ(repeat.td3.learning_rate, 3e-4f);
  TrainConfig tla;
  EXPECT_FLOAT_EQ(tla.learner_config(2.0f).gate.learning_rate, 3e-4f);
  temporl.apply_override("repeat_learning_rate=0");
  EXPECT_THROW(temporl.validate(), InvalidInput);
}

// One order for tla_train's flags and train.launch's arguments: the file, then each named
// argument given, then the free overrides.
TEST(TrainConfig, NamedArgumentsOverrideTheFileAndOverridesThem) {
  const std::string file = std::string(TLA_CONFIG_DIR) + "/Pendulum-v1.yaml";
  RunArguments arguments;
  EXPECT_EQ(resolve_run_config(file, arguments).steps, resolve_config(file, {}).steps);
  arguments.steps = "1200";
  arguments.algo = "td3";
  EXPECT_EQ(resolve_run_config(file, arguments).steps, 1200u);
  EXPECT_EQ(resolve_run_config(file, arguments).algo, Algorithm::kTd3);
  arguments.overrides = {"steps=900"};
  EXPECT_EQ(resolve_run_config(file, arguments).steps, 900u);
}

TEST(TrainConfig, AJoiningActorGroupTakesTheLearnersConfigWithItsIndexAndSeed) {
  const TrainConfig learner = resolve_config("", {"env=Pendulum-v1", "seed=7", "sync=false", "actor_groups=3",
                                                  "time_scale=10", "batch_size=32"});
  const TrainConfig group = group_config(learner.to_yaml(), 2);
  EXPECT_EQ(group.actor_group, 2);
  EXPECT_EQ(group.seed, 9u);
  EXPECT_EQ(group.batch_size, 32);
  EXPECT_EQ(group.time_scale, 10.0);
  EXPECT_THROW(group_config(learner.to_yaml(), 3), InvalidInput);  // outside actor_groups
  const TrainConfig sync_run = resolve_config("", {"env=Pendulum-v1"});
  try {
    group_config(sync_run.to_yaml(), 0);
    ADD_FAILURE() << "a sync run was joined";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sync:", 0), 0u) << e.what();
  }
}

TEST(TrainConfig, SeveralActorGroupsRunAsynchronouslyOnly) {
  EXPECT_THROW(resolve_config("", {"actor_groups=2"}), InvalidInput);
  EXPECT_THROW(resolve_config("", {"sync=false", "actor_groups=0"}), InvalidInput);
  EXPECT_EQ(resolve_config("", {"sync=false", "actor_groups=2", "actor_group=1"}).actor_group, 1);
}

}  // namespace tla
