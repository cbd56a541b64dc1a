# SPDX-License-Identifier: MIT
# Warning and sanitizer flags for pathfinder's own programs and tests (never for consumers).
add_library(pathfinder_dev_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pathfinder_dev_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
    # No fused multiply-add contraction: the study's numbers must be the same bits on every
    # platform, and FMA rounds differently (GCC contracts by default in GNU mode).
    -ffp-contract=off)
  if(PATHFINDER_WARNINGS_AS_ERRORS)
    target_compile_options(pathfinder_dev_flags INTERFACE -Werror)
  endif()
  if(PATHFINDER_SANITIZE)
    target_compile_options(pathfinder_dev_flags INTERFACE -fsanitize=address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(pathfinder_dev_flags INTERFACE -fsanitize=address,undefined)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC's -Wmaybe-uninitialized gives false positives inside libstdc++ (std::regex,
      # std::function) once ASan instruments the code; GCC's manual warns of this.
      target_compile_options(pathfinder_dev_flags INTERFACE -Wno-maybe-uninitialized)
    else()
      # UBSan checks pathfinder's functions, not the third-party headers' (ubsan_ignore.txt).
      target_compile_options(pathfinder_dev_flags INTERFACE
        "-fsanitize-ignorelist=${CMAKE_CURRENT_LIST_DIR}/ubsan_ignore.txt")
    endif()
  endif()
  if(NOT PATHFINDER_HOT_INLINE)
    # Forced inlining doubles the compile time of every search instantiation; the test build
    # measures no speed, so it compiles the hot path as plain inline functions (same results).
    target_compile_definitions(pathfinder_dev_flags INTERFACE PATHFINDER_NO_HOT_INLINE)
  endif()
elseif(MSVC)
  target_compile_options(pathfinder_dev_flags INTERFACE /W4 /permissive-)
  if(PATHFINDER_WARNINGS_AS_ERRORS)
    target_compile_options(pathfinder_dev_flags INTERFACE /WX)
  endif()
endif()

# Extra compile flags of the units that spend their time being compiled, not run: test programs
# whose tests take little time, the compile-only checks and the programs the tests run only
# briefly. The `test` preset sets -O0, which compiles them about 30 % faster; the test programs
# marked RUNS_LONG (and the study and DQN programs) would run 3-50x longer at -O0.
set(PATHFINDER_QUICK_TEST_FLAGS "" CACHE STRING
  "Compile flags appended for test units that run briefly (the test preset: -O0)")
separate_arguments(pathfinder_quick_test_flags NATIVE_COMMAND "${PATHFINDER_QUICK_TEST_FLAGS}")
# pathfinder_quick_test_build(target...): applies PATHFINDER_QUICK_TEST_FLAGS to the targets.
function(pathfinder_quick_test_build)
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} PRIVATE ${pathfinder_quick_test_flags})
  endforeach()
endfunction()

# Adds every immediate subdirectory of the current source directory that has a CMakeLists.txt,
# in sorted order, so modules can add their own tests and programs without editing a shared list.
function(pathfinder_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${child}" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt")
      add_subdirectory("${child}")
    endif()
  endforeach()
endfunction()
