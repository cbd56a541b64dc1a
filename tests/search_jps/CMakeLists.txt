# SPDX-License-Identifier: MIT
pathfinder_add_test(test_jps SOURCES jps.cpp movingai.cpp smoothing.cpp LABELS search RUNS_LONG)
