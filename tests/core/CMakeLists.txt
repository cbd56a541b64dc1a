# SPDX-License-Identifier: MIT
pathfinder_add_test(test_core SOURCES random.cpp atomic_file.cpp number_text.cpp LABELS core)
target_compile_definitions(test_core PRIVATE PATHFINDER_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
