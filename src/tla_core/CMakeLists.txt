cmake_minimum_required(VERSION 3.10)
project(tla_core)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_library(OPENBLAS_LIBRARY NAMES openblas REQUIRED)
# mujoco's package config looks for OpenGL; GLVND is what Debian ships (and silences CMP0072)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)
find_package(box2d REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)
# oneDNN (sgemm and matmul) for most of the networks' products; its threads are OpenMP's, which gemm.cpp limits
# (the library only: no source is compiled with -fopenmp).
find_library(DNNL_LIBRARY NAMES dnnl REQUIRED)
find_path(DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.h REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tla_core
  DEPENDS EIGEN3
  CFG_EXTRAS tla_core-extras.cmake)

add_library(tla_core
  src/common/rng.cpp
  src/common/data_directory.cpp
  src/common/gym_random_state.cpp
  src/common/archive.cpp
  src/common/durable_file.cpp
  src/envs/env.cpp
  src/envs/pendulum.cpp
  src/envs/mountain_car.cpp
  src/envs/decision_budget.cpp
  src/envs/gridworld.cpp
  src/envs/mujoco_env.cpp
  src/envs/inverted_pendulum.cpp
  src/envs/inverted_double_pendulum.cpp
  src/envs/hopper.cpp
  src/envs/walker2d.cpp
  src/envs/half_cheetah.cpp
  src/envs/ant.cpp
  src/envs/lunar_lander.cpp
  src/envs/registry.cpp
  src/envs/c_api.cpp
  src/nn/gemm.cpp
  src/nn/mlp.cpp
  src/nn/fused_passes.cpp
  src/nn/packed_mlp.cpp
  src/nn/adam.cpp
  src/nn/network_file.cpp
  src/common/process.cpp
  src/common/worker_thread.cpp
  src/common/flush_denormals.cpp
  src/common/finite.cpp
  src/common/vector_check.cpp
  src/replay/replay_buffer.cpp
  src/agents/td3.cpp
  src/agents/gate_q.cpp
  src/agents/actor_policy.cpp
  src/agents/gate_policy.cpp
  src/agents/q_table.cpp
  src/agents/tabular_policy.cpp
  src/tla/algorithm.cpp
  src/tla/switch.cpp
  src/tla/network_use.cpp
  src/tla/transition_builder.cpp
  src/tla/repetition_builder.cpp
  src/tla/agent_updates.cpp
  src/tla/learner.cpp
  src/tla/learner_stats.cpp
  src/tla/record_sequence.cpp
  src/tla/tla_learner.cpp
  src/tla/tabular_learner.cpp
  src/metrics/episode_metrics.cpp
  src/metrics/evaluation.cpp
  src/metrics/policy_lag.cpp
  src/analysis/pendulum_optimum.cpp
  src/run/sim_driver.cpp
  src/run/clocked_sim.cpp
  src/deploy/observation_adapter.cpp
  src/deploy/command_watchdog.cpp
  src/deploy/robot_bridge.cpp
  src/metrics/latency.cpp
  src/run/train_config.cpp
  src/run/run_directory.cpp
  src/run/run_recorder.cpp
  src/run/run_state.cpp
  src/run/checkpoint_store.cpp
  src/run/checkpoint_assembly.cpp
  src/run/crash_point.cpp
  src/run/progress_line.cpp
  src/run/run_journal.cpp
  src/run/sync_training.cpp
  src/run/async_training.cpp
  src/run/learner_run.cpp
  src/run/components.cpp
  src/run/trainer.cpp
  src/sync/handshake.cpp
  src/sync/update_budget.cpp
  src/run/async_learner.cpp
  src/run/control_clock.cpp
  src/tla/window_rule.cpp)
target_include_directories(tla_core PUBLIC include PRIVATE ${DNNL_INCLUDE_DIR})
# The networks' products go through nn/gemm (oneDNN or OpenBLAS by shape); Eigen's remaining products go to OpenBLAS.
# Every translation unit must agree on EIGEN_USE_BLAS, hence PUBLIC.
target_compile_definitions(tla_core PUBLIC EIGEN_USE_BLAS)
# GCC 12 reports a false -Wmaybe-uninitialized inside its AVX-512 intrinsics when inlining Eigen.
target_compile_options(tla_core PUBLIC -Wall -Wextra -Wno-maybe-uninitialized -O3 -march=native)
# Gym's start states to the last bit: NumPy rounds the product and the sum separately.
set_source_files_properties(src/common/gym_random_state.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The fused passes keep a product and an add apart, as the separate passes they replace did.
set_source_files_properties(src/nn/fused_passes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Adam's fused loop vectorises only if sqrt need not set errno (its argument is never negative).
set_source_files_properties(src/nn/adam.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(tla_core PUBLIC Eigen3::Eigen ${OPENBLAS_LIBRARY} yaml-cpp Threads::Threads PRIVATE mujoco::mujoco box2d::box2d OpenSSL::Crypto ZLIB::ZLIB ${DNNL_LIBRARY} ${OpenMP_CXX_LIBRARIES} ${CMAKE_DL_LIBS})
# The project's MJCF models (an installed executable reads the installed copy: common/data_directory.h);
# TLA_MODEL_DIR in the environment overrides the path.
target_compile_definitions(tla_core PRIVATE TLA_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")

add_executable(tla_train apps/tla_train.cpp)
add_executable(pendulum_optimum apps/pendulum_optimum.cpp)
target_link_libraries(pendulum_optimum tla_core CLI11::CLI11)
target_compile_definitions(tla_train PRIVATE TLA_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../tla_ros/config")
target_link_libraries(tla_train tla_core CLI11::CLI11)

# Benchmarks: separate commands that print their figures (never run as tests).
find_package(benchmark REQUIRED)
add_executable(env_benchmark bench/env_benchmark.cpp)
target_link_libraries(env_benchmark tla_core mujoco::mujoco benchmark::benchmark)
add_executable(checkpoint_benchmark bench/checkpoint_benchmark.cpp)
target_link_libraries(checkpoint_benchmark tla_core CLI11::CLI11)
target_compile_definitions(checkpoint_benchmark PRIVATE TLA_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../tla_ros/config")
add_executable(learner_benchmark bench/learner_benchmark.cpp bench/learner_workload.cpp bench/torch_comparison.cpp)
target_link_libraries(learner_benchmark tla_core benchmark::benchmark)
# learner_benchmark runs the PyTorch reference of its TD3 update and TLA step from the source
# tree, beside its own figures; installed too, for rosrun tla_core torch_reference.py.
target_compile_definitions(learner_benchmark PRIVATE TLA_TORCH_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/bench/torch_reference.py")
catkin_install_python(PROGRAMS bench/torch_reference.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS tla_core tla_train pendulum_optimum env_benchmark learner_benchmark checkpoint_benchmark
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/tla_core DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(TLA_CORE_TESTS common/rng common/data_directory common/gym_random_state common/archive common/durable_file common/handoff common/worker_thread common/flush_denormals common/finite envs/env envs/pendulum envs/mountain_car envs/decision_budget envs/gridworld envs/inverted_pendulum envs/inverted_double_pendulum envs/hopper envs/walker2d envs/half_cheetah envs/ant envs/lunar_lander envs/c_api nn/gemm nn/mlp nn/fused_passes nn/packed_mlp nn/adam nn/network_file replay/replay_buffer agents/td3 agents/gate_q
      agents/actor_policy agents/gate_policy agents/q_table agents/tabular_policy tla/algorithm tla/network_use tla/switch tla/window_rule tla/transition_builder tla/repetition_builder tla/tla_learner tla/tabular_learner metrics/decisions metrics/episode_metrics metrics/evaluation metrics/policy_lag
      run/sim_driver run/train_config run/trainer run/run_recorder run/run_state run/checkpoint_store run/checkpoint_assembly run/progress_line run/run_directory run/run_journal run/sync_training run/async_training run/learner_run sync/handshake sync/update_budget run/async_learner run/control_clock run/clocked_sim deploy/observation_adapter deploy/command_watchdog deploy/robot_bridge metrics/latency analysis/pendulum_optimum)
  # Its reference chains, like the passes, keep a product and an add apart.
  set_source_files_properties(test/nn/fused_passes_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
  foreach(test_path ${TLA_CORE_TESTS})
    string(REPLACE "/" "_" test_name ${test_path})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/${test_path}_test.cpp)
      catkin_add_gtest(${test_name}_test test/${test_path}_test.cpp)
      target_link_libraries(${test_name}_test tla_core mujoco::mujoco box2d::box2d gtest_main)
      target_compile_definitions(${test_name}_test PRIVATE TLA_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../tla_ros/config")
    endif()
  endforeach()
  # tla_train killed and resumed, as processes of the binary.
  catkin_add_gtest(apps_tla_train_test test/apps/tla_train_test.cpp)
  target_link_libraries(apps_tla_train_test tla_core gtest_main)
  target_compile_definitions(apps_tla_train_test PRIVATE TLA_TRAIN_BINARY="$<TARGET_FILE:tla_train>")
  add_dependencies(apps_tla_train_test tla_train)
  # bench/torch_reference.py against our TD3 and gate updates. It needs python3-torch, which the
  # project's test command installs, so a missing torch fails the test rather than skipping it.
  catkin_add_gtest(bench_torch_reference_test test/bench/torch_reference_test.cpp bench/learner_workload.cpp)
  target_include_directories(bench_torch_reference_test PRIVATE bench)
  target_link_libraries(bench_torch_reference_test tla_core gtest_main)
  target_compile_definitions(bench_torch_reference_test PRIVATE
    TLA_TORCH_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/bench/torch_reference.py")
  # bench/torch_td3_env.py, a PyTorch TD3 on our envs through envs/c_api.h (libtla_core.so from catkin's environment).
  add_test(NAME bench_torch_td3_env_test
    COMMAND ${CATKIN_ENV} ${PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/bench/test_torch_td3_env.py)
endif()
