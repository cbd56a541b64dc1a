# SPDX-License-Identifier: MIT
# The dynamic worlds of #25 (rl/moving_obstacles.hpp, dynamic_environment.hpp,
# hindsight_optimum.hpp, hybrid_agent.hpp, local_policies.hpp): a folder of their own so the rl
# tests' program stays as it is.
pathfinder_add_test(test_rl_dynamic
  SOURCES moving_obstacles.cpp hindsight_optimum.cpp hybrid_agent.cpp
  LABELS rl dynamic)
pathfinder_add_test(test_question5_walkers SOURCES question5_walkers.cpp LABELS rl dynamic)
target_include_directories(test_question5_walkers PRIVATE "${PROJECT_SOURCE_DIR}/examples/dynamic/src")
