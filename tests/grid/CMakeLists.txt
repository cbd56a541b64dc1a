# SPDX-License-Identifier: MIT
pathfinder_add_test(test_grid SOURCES grid.cpp ascii_map.cpp movingai.cpp generate.cpp components.cpp
  text_reader.cpp
  LABELS grid RUNS_LONG)
