# SPDX-License-Identifier: MIT
pathfinder_add_program(pathfinder_astar SOURCES main.cpp QUICK_IN_TESTS)
target_compile_definitions(pathfinder_astar PRIVATE PATHFINDER_DEMO_MAP="${PROJECT_SOURCE_DIR}/data/maps/demo.txt")
