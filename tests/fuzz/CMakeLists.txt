# SPDX-License-Identifier: MIT
# Fuzz targets of the text readers (tests/fuzz/README.md). All targets are built into one
# program, twice:
#  - always, as fuzz_replay (replay_main.cpp): an ordinary ctest test per target replays its
#    seed corpus (corpus/<target>/), under whatever compiler builds the tests;
#  - with -DPATHFINDER_FUZZ=ON (the `fuzz` preset, clang only), as the libFuzzer program fuzz_all
#    under ASan and UBSan, fuzzing the target named by $PATHFINDER_FUZZ_TARGET; scripts/fuzz.sh
#    builds it and runs each target.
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
    set(reader "${PROJECT_SOURCE_DIR}/examples/study/src/study_file.cpp")
    target_sources(${executable} PRIVATE "${reader}")
    set_source_files_properties("${reader}" PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    target_include_directories(${executable} PRIVATE "${PROJECT_SOURCE_DIR}/examples/study/src")
    target_link_libraries(${executable} PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
  endif()
endfunction()

# One program holds every target (each registers itself by name: fuzz_registry.hpp), so a build
# compiles the targets' shared headers once.
set(pathfinder_fuzz_sources "")
foreach(target IN LISTS pathfinder_fuzz_targets)
  list(APPEND pathfinder_fuzz_sources ${target}.cpp)
endforeach()
add_executable(fuzz_replay replay_main.cpp ${pathfinder_fuzz_sources})
target_link_libraries(fuzz_replay PRIVATE pathfinder::pathfinder pathfinder_dev_flags)
pathfinder_quick_test_build(fuzz_replay)
add_dependencies(pathfinder_unit_tests fuzz_replay)
if(PATHFINDER_UNITY_TESTS)
  set_target_properties(fuzz_replay PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
endif()
if("study_file" IN_LIST pathfinder_fuzz_targets)
  if(TARGET pathfinder_study_app)
    # The tests' build has the study application already: link its reader, do not recompile it.
    target_compile_definitions(fuzz_replay PRIVATE PATHFINDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(fuzz_replay PRIVATE pathfinder_study_app)
  else()
    pathfinder_fuzz_extras(fuzz_replay study_file)
  endif()
endif()
foreach(target IN LISTS pathfinder_fuzz_targets)
  add_test(NAME "fuzz_replay: ${target}"
    COMMAND fuzz_replay ${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  set_tests_properties("fuzz_replay: ${target}" PROPERTIES LABELS "fuzz"
    PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs through ${target}")
endforeach()

if(PATHFINDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PATHFINDER_FUZZ needs clang (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_executable(fuzz_all libfuzzer_entry.cpp ${pathfinder_fuzz_sources})
  target_link_libraries(fuzz_all PRIVATE pathfinder::pathfinder pathfinder_dev_flags)
  if("study_file" IN_LIST pathfinder_fuzz_targets)
    pathfinder_fuzz_extras(fuzz_all study_file)
  endif()
  set_target_properties(fuzz_all PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  target_compile_options(fuzz_all PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_all PRIVATE -fsanitize=fuzzer,address,undefined)
  add_custom_target(pathfinder_fuzz DEPENDS fuzz_all)
  # Names of the targets, one a line, for scripts/fuzz.sh.
  string(REPLACE ";" "\n" pathfinder_fuzz_target_lines "${pathfinder_fuzz_targets}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt" "${pathfinder_fuzz_target_lines}\n")
endif()
