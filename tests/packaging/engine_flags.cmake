# SPDX-License-Identifier: MIT
# An engine's flags: the standard-library-only headers (config, core, grid, search, schedule,
# their module headers) and the single header pathfinder_search.hpp compile with no warning
# under
#   -std=c++17 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -fno-exceptions -fno-rtti
# (-Werror, -fsyntax-only: the front end only, which is where these warnings come from). A unit
# that includes all of those headers and instantiates their templates (engine_flags_use.cpp) is
# checked against the headers and against the single header, since a template's body is only
# checked once it is instantiated; the single header is also compiled alone. With
# -DPER_HEADER=ON every one of those headers is compiled alone as well (CI runs that from
# scripts/check_headers.sh; ctest runs the three units above, which see the same warnings).
#
#   cmake -DCOMPILER=clang++ -DSOURCE_DIR=<checkout> [-DSINGLE_DIR=<dir>] [-DPER_HEADER=ON [-DWORK_DIR=<dir>]] -P tests/packaging/engine_flags.cmake
#   cmake -DCOMPILER=none -DSOURCE_DIR=<checkout> -DLIST_HEADERS=<file> -P tests/packaging/engine_flags.cmake
#     (writes the list of standard-library-only headers into <file> and checks nothing)
#
# (WORK_DIR holds the one-line unit of the per-header pass; default: the current directory.)
#
# COMPILER is a program name (g++ or clang++; versioned names such as clang++-14 are tried
# too). When it is not installed the check prints "SKIPPED: ..." and succeeds, which ctest
# reports as a skipped test. SINGLE_DIR holds pathfinder_search.hpp (default: the committed
# single_include/pathfinder; ctest passes the freshly regenerated copy).
cmake_minimum_required(VERSION 3.17)
if(NOT DEFINED COMPILER OR NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DCOMPILER=g++|clang++ -DSOURCE_DIR=<checkout> [-DSINGLE_DIR=<dir>] -P engine_flags.cmake")
endif()
if(NOT DEFINED SINGLE_DIR)
  set(SINGLE_DIR "${SOURCE_DIR}/single_include/pathfinder")
endif()

# The standard-library-only headers: the one list of them (scripts/check_headers.sh reads it).
set(include "${SOURCE_DIR}/include")
set(headers "")
foreach(module IN ITEMS config core grid search schedule)
  file(GLOB module_headers "${include}/pathfinder/${module}/*.hpp")
  list(SORT module_headers)
  list(APPEND headers ${module_headers})
  if(EXISTS "${include}/pathfinder/${module}.hpp")
    list(APPEND headers "${include}/pathfinder/${module}.hpp")
  endif()
endforeach()
if(DEFINED LIST_HEADERS)
  # Only write that list, one path a line relative to SOURCE_DIR, into the file LIST_HEADERS.
  set(text "")
  foreach(header IN LISTS headers)
    file(RELATIVE_PATH shown "${SOURCE_DIR}" "${header}")
    string(APPEND text "${shown}\n")
  endforeach()
  file(WRITE "${LIST_HEADERS}" "${text}")
  return()
endif()

set(names "${COMPILER}")
foreach(version RANGE 20 12 -1)
  list(APPEND names "${COMPILER}-${version}")
endforeach()
find_program(cxx NAMES ${names})
if(NOT cxx)
  message("SKIPPED: ${COMPILER} is not installed, so the engine flags were not checked with it")
  return()
endif()

set(flags -std=c++17 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -fno-exceptions -fno-rtti
  -Werror -fsyntax-only)

set(failures "")
set(checked 0)
# Runs the compiler on `source` (a header is compiled as C++ on its own) with extra arguments.
function(check source)
  execute_process(COMMAND "${cxx}" ${flags} ${ARGN} -x c++ "${source}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
  math(EXPR n "${checked} + 1")
  set(checked ${n} PARENT_SCOPE)
  if(NOT code EQUAL 0 OR NOT out STREQUAL "")
    string(APPEND failures "\n---- ${source} ${ARGN}\n${out}")
    set(failures "${failures}" PARENT_SCOPE)
  endif()
endfunction()

if(PER_HEADER)
  # Each header alone, included twice (its include guard).
  string(MAKE_C_IDENTIFIER "${COMPILER}" unit_name)
  if(NOT DEFINED WORK_DIR)
    set(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  set(unit "${WORK_DIR}/engine_flags_${unit_name}.cpp")
  foreach(header IN LISTS headers)
    file(WRITE "${unit}" "#include \"${header}\"\n#include \"${header}\"\n")
    check("${unit}" "-I${include}")
    string(REPLACE "---- ${unit}" "---- ${header}" failures "${failures}")
  endforeach()
  file(REMOVE "${unit}")
endif()
set(single "${SINGLE_DIR}/pathfinder_search.hpp")
if(NOT EXISTS "${single}")
  message(FATAL_ERROR "${single} not found (regenerate it: cmake -P scripts/amalgamate.cmake)")
endif()
check("${single}")
set(use "${CMAKE_CURRENT_LIST_DIR}/engine_flags_use.cpp")
check("${use}" "-I${include}")
check("${use}" "-I${SINGLE_DIR}" -DPATHFINDER_ENGINE_FLAGS_SINGLE_HEADER)

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "engine flags (${cxx}): warnings or errors in the standard-library-only headers:${failures}")
endif()
message(STATUS "engine flags (${cxx}): ${checked} compilations, no warning")
