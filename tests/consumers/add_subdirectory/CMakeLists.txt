# SPDX-License-Identifier: MIT
# Consumer: pathfinder's source tree added with add_subdirectory, as an engine vendors it: the
# grid and search modules only (the find_package consumer includes the whole library). Its
# tests, examples and benchmarks must stay off when it is not the top-level project.
cmake_minimum_required(VERSION 3.17)
project(pathfinder_add_subdirectory_consumer LANGUAGES CXX)
add_subdirectory(${PATHFINDER_SOURCE_DIR} pathfinder)
if(TARGET pathfinder_astar OR TARGET pathfinder_catch_main)
  message(FATAL_ERROR "pathfinder built its own programs or tests as a subproject")
endif()
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE pathfinder::pathfinder)
target_compile_definitions(consumer PRIVATE PATHFINDER_CONSUMER_ENGINE)
