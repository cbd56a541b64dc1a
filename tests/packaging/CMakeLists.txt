# SPDX-License-Identifier: MIT
# Packaging: the single headers are fresh and compile alone; consumer projects build and run.
set(single_dir "${PROJECT_SOURCE_DIR}/single_include/pathfinder")
set(fresh_dir "${CMAKE_CURRENT_BINARY_DIR}/fresh")

add_test(NAME "single_include: regenerate"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT_DIR=${fresh_dir} -P ${PROJECT_SOURCE_DIR}/scripts/amalgamate.cmake)
set_tests_properties("single_include: regenerate" PROPERTIES FIXTURES_SETUP single_fresh LABELS packaging)
foreach(header pathfinder.hpp pathfinder_search.hpp)
  add_test(NAME "single_include: ${header} is fresh"
    COMMAND ${CMAKE_COMMAND} -E compare_files ${single_dir}/${header} ${fresh_dir}/${header})
  set_tests_properties("single_include: ${header} is fresh" PROPERTIES FIXTURES_REQUIRED single_fresh LABELS packaging)
endforeach()

# Each single header compiles alone: only its own directory on the include path.
add_executable(single_search_alone single_search_alone.cpp)
target_compile_features(single_search_alone PRIVATE cxx_std_17)
target_include_directories(single_search_alone PRIVATE ${single_dir})
target_link_libraries(single_search_alone PRIVATE pathfinder_dev_flags)
pathfinder_quick_test_build(single_search_alone)
add_test(NAME "single_include: pathfinder_search.hpp alone" COMMAND single_search_alone)
set_tests_properties("single_include: pathfinder_search.hpp alone" PROPERTIES LABELS packaging)
if(PATHFINDER_THIRD_PARTY_TARGETS)
  add_executable(single_whole_alone single_whole_alone.cpp)
  target_compile_features(single_whole_alone PRIVATE cxx_std_17)
  target_include_directories(single_whole_alone PRIVATE ${single_dir})
  target_link_libraries(single_whole_alone PRIVATE pathfinder_dev_flags ${PATHFINDER_THIRD_PARTY_TARGETS})
  pathfinder_quick_test_build(single_whole_alone)
  add_test(NAME "single_include: pathfinder.hpp alone" COMMAND single_whole_alone)
  set_tests_properties("single_include: pathfinder.hpp alone" PROPERTIES LABELS packaging)
endif()

# An engine's flags: the standard-library-only headers and the regenerated single header compile
# without a warning under -Wall -Wextra -Wpedantic -Wshadow -Wconversion -fno-exceptions
# -fno-rtti, with g++ and with clang++ (reported as skipped when one is not installed).
foreach(compiler IN ITEMS g++ clang++)
  add_test(NAME "engine flags: ${compiler}"
    COMMAND ${CMAKE_COMMAND} -DCOMPILER=${compiler} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSINGLE_DIR=${fresh_dir}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_flags.cmake)
  set_tests_properties("engine flags: ${compiler}" PROPERTIES FIXTURES_REQUIRED single_fresh LABELS packaging
    SKIP_REGULAR_EXPRESSION "SKIPPED:" COST 10)
endforeach()

# That every header compiles on its own is checked one unit a module in the test build
# (tests/self_contained) and one unit a header in CI (scripts/check_headers.sh).

# Consumer projects, configured and built from scratch by ctest, without optimisation (their one
# query checks that the package works; -O3 only made each build 60 % longer).
set(consumer_dir "${PROJECT_SOURCE_DIR}/tests/consumers")
set(prefix "${CMAKE_CURRENT_BINARY_DIR}/install-prefix")
# COST: the longest tests start first in a fresh ctest run (no timings of earlier runs yet).
add_test(NAME "consumer: install" COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties("consumer: install" PROPERTIES FIXTURES_SETUP installed LABELS "packaging;consumer" COST 30)
add_test(NAME "consumer: find_package"
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer_dir}/find_package ${CMAKE_CURRENT_BINARY_DIR}/find_package
    --build-generator ${CMAKE_GENERATOR} --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
    --test-command consumer)
set_tests_properties("consumer: find_package" PROPERTIES FIXTURES_REQUIRED installed LABELS "packaging;consumer" COST 30)
add_test(NAME "consumer: add_subdirectory"
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer_dir}/add_subdirectory ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
    --build-generator ${CMAKE_GENERATOR} --build-options -DPATHFINDER_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
    --test-command consumer)
set_tests_properties("consumer: add_subdirectory" PROPERTIES LABELS "packaging;consumer" COST 30)
add_test(NAME "consumer: single header"
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer_dir}/single_header ${CMAKE_CURRENT_BINARY_DIR}/single_header
    --build-generator ${CMAKE_GENERATOR} --build-options -DPATHFINDER_SINGLE_INCLUDE_DIR=${single_dir} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
    --test-command consumer)
set_tests_properties("consumer: single header" PROPERTIES LABELS "packaging;consumer")

# `cmake --build <dir> --target single_include` regenerates the committed single headers.
add_custom_target(single_include
  COMMAND ${CMAKE_COMMAND} -P ${PROJECT_SOURCE_DIR}/scripts/amalgamate.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating single_include/pathfinder")
