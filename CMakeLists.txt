# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.17...3.25)

# The version lives in include/pathfinder/config/version.hpp only.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/pathfinder/config/version.hpp" pathfinder_version_header)
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "#define PATHFINDER_VERSION_${part} ([0-9]+)" _ "${pathfinder_version_header}")
  set(pathfinder_version_${part} "${CMAKE_MATCH_1}")
endforeach()

project(pathfinder
  VERSION "${pathfinder_version_MAJOR}.${pathfinder_version_MINOR}.${pathfinder_version_PATCH}"
  DESCRIPTION "Header-only grid pathfinding by planning (A*, JPS) and by learning (Q-learning)"
  HOMEPAGE_URL "https://github.com/pathfinder-dev/pathfinder"
  LANGUAGES CXX)

if(NOT DEFINED PROJECT_IS_TOP_LEVEL) # CMake < 3.21
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PROJECT_IS_TOP_LEVEL)
endif()

option(PATHFINDER_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(PATHFINDER_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(PATHFINDER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(PATHFINDER_INSTALL "Generate the install target" ${PROJECT_IS_TOP_LEVEL})
option(PATHFINDER_BUILD_PYTHON "Build the Python module (pybind11, numpy; python/install.sh installs it); the test preset turns it on" OFF)
option(PATHFINDER_WARNINGS_AS_ERRORS "Build tests and examples with -Werror" OFF)
option(PATHFINDER_SANITIZE "Build tests and examples with AddressSanitizer and UBSan" OFF)
option(PATHFINDER_UNITY_TESTS "Compile each test program, the study application, pathfinder_dqn and the Python module as a few unity translation units (faster clean builds, same results)" OFF)
option(PATHFINDER_HOT_INLINE "Force-inline the search's hot path in tests and programs (off: faster builds, same results)" ON)
set(PATHFINDER_MOVINGAI_DIR "${PROJECT_SOURCE_DIR}/../shared/data/movingai" CACHE PATH
  "MovingAI maps and scenarios for the ground-truth tests (skipped when absent)")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PathfinderDependencies)

# pathfinder::search: the modules that use the standard library alone (config, core, grid,
# search, schedule), what an engine takes for pathfinding without third-party headers.
add_library(pathfinder_search INTERFACE)
add_library(pathfinder::search ALIAS pathfinder_search)
set_target_properties(pathfinder_search PROPERTIES EXPORT_NAME search)
target_include_directories(pathfinder_search INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(pathfinder_search INTERFACE cxx_std_17)

# pathfinder::pathfinder: the whole library; links the third-party libraries the rl (Eigen),
# stats (Boost.Math) and report (fmt) headers need, when they are present.
add_library(pathfinder INTERFACE)
add_library(pathfinder::pathfinder ALIAS pathfinder)
target_link_libraries(pathfinder INTERFACE pathfinder_search ${PATHFINDER_THIRD_PARTY_TARGETS})

include(PathfinderWarnings)

# Testing is enabled before the benchmarks are added: they register smoke runs of their own.
if(PATHFINDER_BUILD_TESTS)
  enable_testing()
endif()
# Programs first, so the tests can check them (if(TARGET ...) needs them defined).
if(PATHFINDER_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PATHFINDER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# After the programs (its tests run pathfinder_astar), before the tests.
if(PATHFINDER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PATHFINDER_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PATHFINDER_INSTALL)
  include(PathfinderInstall)
endif()
