#include "tla_core/envs/c_api.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tla_core/envs/registry.h"

namespace tla {
namespace {

struct FreeEnv {
  void operator()(TlaEnv* env) const { tla_env_free(env); }
};
using EnvHandle = std::unique_ptr<TlaEnv, FreeEnv>;

EnvHandle open(const char* name) {
  char error[256] = "";
  EnvHandle env(tla_env_new(name, error, sizeof error));
  EXPECT_NE(env, nullptr) << error;
  return env;
}

TEST(EnvCApi, StepsLikeTheEnvItWraps) {
  const EnvHandle wrapped = open("InvertedDoublePendulum-v2");
  const std::unique_ptr<Env> direct = make_env("InvertedDoublePendulum-v2");
  ASSERT_EQ(tla_env_observation_size(wrapped.get()), 11);
  ASSERT_EQ(tla_env_action_size(wrapped.get()), 1);
  EXPECT_EQ(tla_env_max_episode_steps(wrapped.get()), 1000);
  float low = 0.0f, high = 0.0f;
  tla_env_action_bounds(wrapped.get(), &low, &high);
  EXPECT_EQ(low, -1.0f);
  EXPECT_EQ(high, 1.0f);

  std::vector<float> observation(11);
  char error[256] = "";
  ASSERT_EQ(tla_env_reset(wrapped.get(), 7, 1, observation.data(), error, sizeof error), 0) << error;
  const Vector start = direct->reset(7);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(observation[i], start[i]) << "observation " << i;

  for (int step = 0; step < 5; ++step) {
    const float action = 0.3f - 0.2f * static_cast<float>(step);
    double reward = 0.0;
    int terminal = -1, truncated = -1;
    ASSERT_EQ(tla_env_step(wrapped.get(), &action, 1, observation.data(), &reward, &terminal, &truncated, error,
                           sizeof error),
              0)
        << error;
    const StepResult& expected = direct->step(Vector::Constant(1, action));
    for (int i = 0; i < 11; ++i) EXPECT_EQ(observation[i], expected.observation[i]) << "step " << step;
    EXPECT_EQ(reward, expected.reward);
    EXPECT_EQ(terminal, expected.terminal ? 1 : 0);
    EXPECT_EQ(truncated, expected.truncated ? 1 : 0);
  }
}

TEST(EnvCApi, ResetWithoutReseedContinuesTheStream) {
  const EnvHandle env = open("Pendulum-v1");
  float low = 0.0f, high = 0.0f;
  tla_env_action_bounds(env.get(), &low, &high);
  EXPECT_EQ(low, -2.0f);
  EXPECT_EQ(high, 2.0f);
  std::vector<float> first(3), second(3), again(3);
  ASSERT_EQ(tla_env_reset(env.get(), 3, 1, first.data(), nullptr, 0), 0);
  ASSERT_EQ(tla_env_reset(env.get(), 0, 0, second.data(), nullptr, 0), 0);
  EXPECT_NE(first, second);
  ASSERT_EQ(tla_env_reset(env.get(), 3, 1, again.data(), nullptr, 0), 0);
  EXPECT_EQ(first, again);
}

TEST(EnvCApi, AnUnknownNameIsNullWithTheKnownNames) {
  char error[512] = "";
  EXPECT_EQ(tla_env_new("Nope-v0", error, sizeof error), nullptr);
  EXPECT_NE(std::string(error).find("Pendulum-v1"), std::string::npos) << error;
  EXPECT_EQ(tla_env_new(nullptr, error, sizeof error), nullptr);
  EXPECT_NE(std::string(error).find("name"), std::string::npos) << error;
}

TEST(EnvCApi, ABadActionIsRefusedByFieldAndNothingCrosses) {
  const EnvHandle env = open("Pendulum-v1");
  std::vector<float> observation(3);
  ASSERT_EQ(tla_env_reset(env.get(), 1, 1, observation.data(), nullptr, 0), 0);
  const std::vector<float> before = observation;
  char error[256] = "";
  double reward = 0.0;
  int terminal = 0, truncated = 0;
  const float two[2] = {0.0f, 0.0f};
  EXPECT_EQ(tla_env_step(env.get(), two, 2, observation.data(), &reward, &terminal, &truncated, error, sizeof error),
            -1);
  EXPECT_NE(std::string(error).find("action: expected 1 values, got 2"), std::string::npos) << error;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(tla_env_step(env.get(), &nan, 1, observation.data(), &reward, &terminal, &truncated, error, sizeof error),
            -1);
  EXPECT_NE(std::string(error).find("action"), std::string::npos) << error;
  EXPECT_EQ(observation, before);
  // a short error buffer is cut, still terminated
  char tiny[8];
  EXPECT_EQ(tla_env_step(env.get(), two, 2, observation.data(), &reward, &terminal, &truncated, tiny, sizeof tiny), -1);
  EXPECT_EQ(std::string(tiny), "action:");
}

}  // namespace
}  // namespace tla
