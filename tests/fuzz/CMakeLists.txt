# SPDX-License-Identifier: MIT
# Fuzz targets of the text readers (tests/fuzz/README.md). Each target is built twice:
#  - always, as an ordinary ctest test that replays its seed corpus (corpus/<target>/) through
#    replay_main.cpp, under whatever compiler builds the tests;
#  - with -DPATHFINDER_FUZZ=ON (the `fuzz` preset, clang only), as a libFuzzer program
#    fuzz_<target> under ASan and UBSan; scripts/fuzz.sh builds and runs them.
option(PATHFINDER_FUZZ "Build the libFuzzer targets (clang: -fsanitize=fuzzer,address,undefined)" OFF)

set(pathfinder_fuzz_targets ascii_map movingai_map scenario map_file read_numbers q_table)
# The study-file target compiles the study application's reader (examples/study/src/study_file.cpp)
# into itself, so it needs the reader's libraries but none of the programs.
find_package(tomlplusplus 3 QUIET CONFIG)
find_package(nlohmann_json 3 QUIET CONFIG)
if(TARGET tomlplusplus::tomlplusplus AND TARGET nlohmann_json::nlohmann_json AND TARGET Eigen3::Eigen)
  list(APPEND pathfinder_fuzz_targets study_file)
else()
  message(STATUS "pathfinder: the study-file fuzz target is not built (needs toml++, nlohmann/json and Eigen)")
endif()

# Extra sources and libraries of a target.
function(pathfinder_fuzz_extras executable target)
  target_compile_definitions(${executable} PRIVATE PATHFINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(target STREQUAL "study_file")
    target_sources(${executable} PRIVATE "${PROJECT_SOURCE_DIR}/examples/study/src/study_file.cpp")
    target_include_directories(${executable} PRIVATE "${PROJECT_SOURCE_DIR}/examples/study/src")
    target_link_libraries(${executable} PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
  endif()
endfunction()

foreach(target IN LISTS pathfinder_fuzz_targets)
  add_executable(fuzz_replay_${target} ${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE pathfinder::pathfinder pathfinder_dev_flags)
  pathfinder_fuzz_extras(fuzz_replay_${target} ${target})
  add_test(NAME "fuzz_replay: ${target}"
    COMMAND fuzz_replay_${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  set_tests_properties("fuzz_replay: ${target}" PROPERTIES LABELS "fuzz" PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs")
endforeach()

if(PATHFINDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PATHFINDER_FUZZ needs clang (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_custom_target(pathfinder_fuzz)
  foreach(target IN LISTS pathfinder_fuzz_targets)
    add_executable(fuzz_${target} ${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE pathfinder::pathfinder pathfinder_dev_flags)
    pathfinder_fuzz_extras(fuzz_${target} ${target})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_dependencies(pathfinder_fuzz fuzz_${target})
  endforeach()
endif()
