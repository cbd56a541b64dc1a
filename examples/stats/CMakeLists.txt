# SPDX-License-Identifier: MIT
# pathfinder_stats: the statistics module on the command line (needs Boost.Math and fmt).
if(TARGET Boost::headers AND TARGET fmt::fmt)
  pathfinder_add_program(pathfinder_stats SOURCES main.cpp QUICK_IN_TESTS)
else()
  message(STATUS "pathfinder: pathfinder_stats skipped (needs Boost headers and fmt)")
endif()
