# SPDX-License-Identifier: MIT
# The Python module `pathfinder` (pybind11): python/src/*.cpp build the extension
# `pathfinder._pathfinder`, python/pathfinder/*.py are the package around it. The package is
# assembled in <build>/python/pathfinder, so `PYTHONPATH=<build>/python python3 -c 'import
# pathfinder'` works in the build tree; python/install.sh copies it into an interpreter's
# site-packages.
#
# The interpreter: PATHFINDER_PYTHON_EXECUTABLE, by default Debian's /usr/bin/python3 when it
# exists (the one python3-numpy, python3-pytest and python3-pybind11 install into; a pyenv or
# venv `python3` earlier on PATH does not see them), else whatever FindPython3 finds.
if(NOT DEFINED PATHFINDER_PYTHON_EXECUTABLE)
  if(EXISTS /usr/bin/python3)
    set(pathfinder_default_python /usr/bin/python3)
  else()
    find_program(pathfinder_default_python NAMES python3 python)
  endif()
  set(PATHFINDER_PYTHON_EXECUTABLE "${pathfinder_default_python}" CACHE FILEPATH
    "The Python interpreter the module is built for")
endif()
set(Python3_EXECUTABLE "${PATHFINDER_PYTHON_EXECUTABLE}" CACHE FILEPATH "" FORCE)
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
set(missing "")
if(NOT Python3_Interpreter_FOUND)
  list(APPEND missing "a Python 3 interpreter (${PATHFINDER_PYTHON_EXECUTABLE})")
endif()
if(NOT Python3_Development.Module_FOUND)
  list(APPEND missing "Python's headers (python3-dev)")
endif()
if(NOT Python3_NumPy_FOUND)
  list(APPEND missing "numpy for ${PATHFINDER_PYTHON_EXECUTABLE} (python3-numpy)")
endif()
if(NOT pybind11_FOUND)
  list(APPEND missing "pybind11 (pybind11-dev)")
endif()
if(NOT TARGET Eigen3::Eigen OR NOT TARGET Boost::headers)
  list(APPEND missing "Eigen and Boost (libeigen3-dev, libboost-dev)")
endif()
if(missing)
  string(REPLACE ";" ", " missing "${missing}")
  message(FATAL_ERROR "PATHFINDER_BUILD_PYTHON is ON but these are missing: ${missing}. "
    "Run scripts/install-deps.sh, or set PATHFINDER_PYTHON_EXECUTABLE to an interpreter that has numpy, "
    "or configure with -DPATHFINDER_BUILD_PYTHON=OFF.")
endif()
message(STATUS "pathfinder: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")

set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/pathfinder")
pybind11_add_module(pathfinder_python MODULE
  src/module.cpp src/grid.cpp src/search.cpp src/incremental.cpp src/rl.cpp src/vector_env.cpp src/stats.cpp)
target_link_libraries(pathfinder_python PRIVATE pathfinder::pathfinder)
target_compile_features(pathfinder_python PRIVATE cxx_std_17)
# Always optimised, also in the Debug-based test preset: its pytest suite runs the MovingAI
# scenarios, batches and environments through the module.
# Preconditions stay checked (src/common.hpp routes PATHFINDER_ASSERT to an exception),
# whatever NDEBUG says.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  if(PATHFINDER_UNITY_TESTS)
    # The seven units each parse pybind11, numpy's headers and the library: two units instead.
    set_target_properties(pathfinder_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  endif()
  target_compile_options(pathfinder_python PRIVATE -O2 -Wall -Wextra -Wshadow -ffp-contract=off)
  if(PATHFINDER_WARNINGS_AS_ERRORS)
    target_compile_options(pathfinder_python PRIVATE -Werror)
  endif()
endif()
set_target_properties(pathfinder_python PROPERTIES
  OUTPUT_NAME _pathfinder
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}"
  LIBRARY_OUTPUT_DIRECTORY_DEBUG "${package_dir}"
  LIBRARY_OUTPUT_DIRECTORY_RELEASE "${package_dir}")
file(GLOB package_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pathfinder/*.py")
foreach(source IN LISTS package_sources)
  get_filename_component(name "${source}" NAME)
  add_custom_command(TARGET pathfinder_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${package_dir}/${name}")
endforeach()
set_property(TARGET pathfinder_python APPEND PROPERTY SOURCES ${package_sources})

# The pytest suite, one ctest case per test file (they run in parallel); label `python`.
if(PATHFINDER_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest"
    RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(pytest_missing)
    message(FATAL_ERROR "PATHFINDER_BUILD_PYTHON with tests needs pytest for ${Python3_EXECUTABLE} (python3-pytest; scripts/install-deps.sh)")
  endif()
  set(test_environment
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1"
    "PATHFINDER_MOVINGAI_DIR_DEFAULT=${PATHFINDER_MOVINGAI_DIR}"
    "PATHFINDER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(TARGET pathfinder_astar)
    list(APPEND test_environment "PATHFINDER_ASTAR_PROGRAM=$<TARGET_FILE:pathfinder_astar>")
  endif()
  file(GLOB test_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py")
  list(REMOVE_ITEM test_files "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_examples.py") # below
  foreach(test_file IN LISTS test_files)
    get_filename_component(test_name "${test_file}" NAME_WE)
    string(REGEX REPLACE "^test_" "" test_name "${test_name}")
    add_test(NAME python.${test_name}
      COMMAND "${Python3_EXECUTABLE}" -m pytest -q -rs -p no:cacheprovider "${test_file}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python.${test_name} PROPERTIES LABELS python ENVIRONMENT "${test_environment}")
  endforeach()
  # The examples (tests/test_examples.py), one case each: shortest_path.py's PNG and SVG checked,
  # dqn_vector_env.py --short held to its tabular baseline. Shown as skipped where matplotlib or
  # torch is absent (scripts/install-deps.sh ci installs both).
  foreach(example IN ITEMS shortest_path dqn_vector_env)
    add_test(NAME python.example.${example}
      COMMAND "${Python3_EXECUTABLE}" -m pytest -q -rs -p no:cacheprovider
        "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_examples.py" -k "test_${example}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python.example.${example} PROPERTIES LABELS "python;program"
      ENVIRONMENT "${test_environment}" SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
  # The benchmark script, smoke-run for a second, as the C++ benchmarks are.
  if(EXISTS "${PROJECT_SOURCE_DIR}/benchmarks/python/bench_python.py")
    add_test(NAME python.bench_python.smoke
      COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/benchmarks/python/bench_python.py" --smoke
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(python.bench_python.smoke PROPERTIES LABELS "python;benchmark" ENVIRONMENT "${test_environment}")
  endif()
endif()
