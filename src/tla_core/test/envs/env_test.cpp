// The Env contract: once an episode runs, a step allocates no memory (the result lives in the
// env; MuJoCo data is allocated once per env). Box2D's contact pool is the one exception.
#include "tla_core/envs/env.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"

// Counts heap allocations made through the C allocator (Eigen, MuJoCo and operator new all end
// here) while `counting` is on; glibc's own entry points do the work.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* pointer, std::size_t size);
extern "C" void* __libc_memalign(std::size_t alignment, std::size_t size);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void note() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  note();
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  note();
  return __libc_realloc(pointer, size);
}
extern "C" void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}

namespace tla {
namespace {

long allocations_during_steps(Env& env, const Vector& action, int steps) {
  env.reset(0);
  env.step(action);  // the first step may size the result's vectors
  allocations = 0;
  counting = true;
  for (int i = 0; i < steps; ++i) {
    const StepResult& r = env.step(action);
    if (r.terminal || r.truncated) break;
  }
  counting = false;
  return allocations.load();
}

TEST(Env, SteppingAllocatesNothing) {
  for (const std::string& name : known_envs()) {
    auto env = make_env(name);
    Vector action = Vector::Zero(env->action_spec().size());
    if (env->discrete_actions() > 0) action[0] = 1.0f;  // move right
    const long allocated = allocations_during_steps(*env, action, 50);
    if (name == "LunarLanderContinuous-v2") {
      // Box2D pools contacts in its block allocator, which takes a new chunk when the first
      // contacts of a world begin (the legs touching down); nothing else is allocated.
      EXPECT_LE(allocated, 2) << name;
    } else {
      EXPECT_EQ(allocated, 0) << name;
    }
  }
}

TEST(Env, TheCounterSeesEigenAllocations) {
  allocations = 0;
  counting = true;
  Vector v = Vector::Zero(1000);
  counting = false;
  EXPECT_GE(allocations.load(), 1);
  EXPECT_EQ(v.size(), 1000);
}

// A checkpoint between episodes keeps an env's random stream, not the env: a new env given that
// stream must reset to the start the old one reaches, and step from it alike, however many
// episodes the old one ran.
TEST(Env, ARestoredRandomStreamResetsToTheSameStart) {
  for (const std::string& name : known_envs()) {
    auto used = make_env(name);
    Vector action = Vector::Constant(used->action_spec().size(), 0.3f);
    if (used->discrete_actions() > 0) action[0] = 1.0f;
    used->reset(7);
    for (int episode = 0; episode < 3; ++episode) {
      for (int i = 0; i < 40; ++i) {
        const StepResult& r = used->step(action);
        if (r.terminal || r.truncated) break;
      }
      used->reset();
    }
    const std::string state = used->random_state();
    auto fresh = make_env(name);
    fresh->set_random_state(state);
    EXPECT_EQ(fresh->random_state(), state) << name;
    ASSERT_EQ(used->reset(), fresh->reset()) << name;
    for (int i = 0; i < 40; ++i) {
      const StepResult a = used->step(action);
      const StepResult b = fresh->step(action);
      ASSERT_EQ(a.observation, b.observation) << name << " step " << i;
      ASSERT_EQ(a.reward, b.reward) << name << " step " << i;
      if (a.terminal || a.truncated) break;
    }
  }
}

TEST(Env, AMalformedRandomStateIsRejected) {
  for (const std::string& name : known_envs()) {
    auto env = make_env(name);
    EXPECT_THROW(env->set_random_state("not a state"), InvalidInput) << name;
  }
}

}  // namespace
}  // namespace tla
