# SPDX-License-Identifier: MIT
pathfinder_add_program(pathfinder_qlearn SOURCES main.cpp QUICK_IN_TESTS)
