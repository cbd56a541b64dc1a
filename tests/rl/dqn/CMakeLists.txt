# SPDX-License-Identifier: MIT
# The DQN headers need Eigen: without it these tests are not built.
if(NOT TARGET Eigen3::Eigen)
  message(STATUS "pathfinder: test_dqn skipped (no Eigen3)")
  return()
endif()
pathfinder_add_test(test_dqn
  SOURCES observation.cpp mlp.cpp dqn.cpp
  LABELS rl dqn)
