# SPDX-License-Identifier: MIT
# pathfinder_dqn: DQN training, evaluation on unseen maps and the generalisation experiment.
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json CONFIG QUIET)
if(NOT TARGET Eigen3::Eigen OR NOT TARGET fmt::fmt OR NOT TARGET Boost::headers OR NOT TARGET CLI11::CLI11
   OR NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "pathfinder: pathfinder_dqn skipped (needs Eigen3, fmt, Boost, CLI11 and nlohmann_json)")
  return()
endif()
pathfinder_add_program(pathfinder_dqn SOURCES main.cpp src/train.cpp src/eval.cpp src/experiment.cpp LIBRARIES CLI11::CLI11 nlohmann_json::nlohmann_json QUICK_IN_TESTS)
# Its four units each parse Eigen, CLI11, fmt and nlohmann/json (12-20 s of compile each at -O0):
# one unit in test builds.
if(PATHFINDER_UNITY_TESTS)
  set_target_properties(pathfinder_dqn PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
endif()
# Eigen's kernels use the vector units of the build machine (AVX2/AVX-512, FMA): the program is
# for this machine, and the same build still gives the same weights for the same seed. The test
# preset turns it off: there the program only runs brief smoke tests at -O0, and -march=native
# made its compile take 50 % longer (27.6 s instead of 18.6 s).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native PATHFINDER_HAS_MARCH_NATIVE)
option(PATHFINDER_DQN_NATIVE "Build pathfinder_dqn and bench_dqn with -march=native" ON)
if(PATHFINDER_HAS_MARCH_NATIVE AND PATHFINDER_DQN_NATIVE)
  # AVX-512 off: GCC 12 warns (-Wmaybe-uninitialized) inside its AVX-512 intrinsics with Eigen.
  target_compile_options(pathfinder_dqn PRIVATE -march=native -mno-avx512f)
endif()
