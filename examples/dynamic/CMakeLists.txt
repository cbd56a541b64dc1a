# SPDX-License-Identifier: MIT
# pathfinder_dynamic: a map with K moving obstacles, the hybrid agent (or A* replanning every
# step) over an episode set; success, collisions, steps over the hindsight optimum, decision time.
pathfinder_add_program(pathfinder_dynamic SOURCES main.cpp QUICK_IN_TESTS)

if(PATHFINDER_BUILD_TESTS)
  set(program $<TARGET_FILE:pathfinder_dynamic>)
  set(maps "${PROJECT_SOURCE_DIR}/data/maps")
  # Fixed seeds; on the study's 20 x 20 map without obstacles the hybrid walks the optimum.
  add_test(NAME "pathfinder_dynamic: no obstacles, the optimum" COMMAND ${program}
    --map ${maps}/study_20x20.txt --obstacles 0 --episodes 3 --json)
  set_tests_properties("pathfinder_dynamic: no obstacles, the optimum" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "\"episodes\": 3, \"successes\": 3, .*\"collisions\": 0, \"steps_over_optimum\": 0,")
  add_test(NAME "pathfinder_dynamic: Q-learning local policy with a sensor" COMMAND ${program}
    --map ${maps}/study_20x20.txt --obstacles 6 --motion patrol --agent hybrid-q --sensor 2
    --train-episodes 300 --episodes 4)
  set_tests_properties("pathfinder_dynamic: Q-learning local policy with a sensor" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "agent            hybrid-q.*decision us")
  set(run_expect "${PROJECT_SOURCE_DIR}/cmake/PathfinderRunExpect.cmake")
  foreach(case IN ITEMS
      "no_map|--obstacles 3|--map is required"
      "agent|--map ${maps}/study_20x20.txt --agent dqn|--agent: unknown agent 'dqn'"
      "motion|--map ${maps}/study_20x20.txt --motion fly|--motion: unknown motion 'fly'"
      "lookahead|--map ${maps}/study_20x20.txt --lookahead 0|--lookahead: must be in"
      "max_steps|--map ${maps}/study_20x20.txt --max-steps 0|--max-steps: must be in"
      "jps_plus_sensor|--map ${maps}/study_20x20.txt --planner jps-plus --sensor 2|--planner jps-plus: refused with --sensor"
      "blocked_start|--map ${maps}/study_20x20.txt --start 1,1 --goal 0,0|--start: \\(1, 1\\)"
      "memory|--map ${maps}/study_20x20.txt --obstacles 100000 --max-steps 100000|above the memory budget"
      "duplicate|--map ${maps}/study_20x20.txt --seed 1 --seed 2|--seed: given more than once")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    set(name "${CMAKE_MATCH_1}")
    set(expected "${CMAKE_MATCH_3}")
    separate_arguments(args UNIX_COMMAND "${CMAKE_MATCH_2}")
    add_test(NAME "pathfinder_dynamic: ${name} exits 2"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=${program} "-DARGS=${args}" -DEXPECT_CODE=2 "-DEXPECT_STDERR=${expected}"
        -DMAX_SECONDS=5 -DMAX_STDERR=300 -DEXPECT_EMPTY_STDOUT=ON -P ${run_expect})
    set_tests_properties("pathfinder_dynamic: ${name} exits 2" PROPERTIES LABELS "rl;program")
  endforeach()
endif()
