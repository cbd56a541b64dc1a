# SPDX-License-Identifier: MIT
pathfinder_add_test(test_core SOURCES random.cpp atomic_file.cpp LABELS core)
