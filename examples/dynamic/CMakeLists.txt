# SPDX-License-Identifier: MIT
# pathfinder_dynamic: a map with K moving obstacles, the hybrid agent (or A* replanning every
# step) over an episode set; success, collisions, steps over the hindsight optimum, decision time.
# `pathfinder_dynamic study`: question 5 of the study (src/question5.*), a preset of its own. It
# draws its figures with the study's header-only SVG writer (examples/study/src/svg/).
pathfinder_add_program(pathfinder_dynamic SOURCES main.cpp src/question5.cpp QUICK_IN_TESTS)
target_include_directories(pathfinder_dynamic PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src"
  "${PROJECT_SOURCE_DIR}/examples/study/src")
if(TARGET Boost::headers)
  target_link_libraries(pathfinder_dynamic PRIVATE Boost::headers)
endif()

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
  # Question 5: the quick preset, its files the same on 1 and 2 threads, its bad flags.
  set(q5_movingai)
  if(IS_DIRECTORY "${PATHFINDER_MOVINGAI_DIR}") # else the report says the maps were skipped
    set(q5_movingai --movingai ${PATHFINDER_MOVINGAI_DIR})
  endif()
  add_test(NAME "pathfinder_dynamic study: quick run" COMMAND ${program} study --quick
    ${q5_movingai} --out ${CMAKE_CURRENT_BINARY_DIR}/question5_quick)
  set_tests_properties("pathfinder_dynamic study: quick run" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "question 5: wrote 5 files")
  add_test(NAME "pathfinder_dynamic study: the same files on 1 and 2 threads"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${program} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/question5_threads
      -DMOVINGAI=${PATHFINDER_MOVINGAI_DIR} -P ${PROJECT_SOURCE_DIR}/tests/dynamic/question5_threads.cmake)
  set_tests_properties("pathfinder_dynamic study: the same files on 1 and 2 threads" PROPERTIES
    LABELS "rl;program")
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
      "duplicate|--map ${maps}/study_20x20.txt --seed 1 --seed 2|--seed: given more than once"
      "study_threads|study --threads 0|--threads: must be in"
      "study_movingai|study --movingai ${maps}/study_20x20.txt|--movingai: '.*' is not a directory"
      "study_flag|study --episodes 3|unknown flag '--episodes'"
      "study_quick_twice|study --quick --quick|--quick: given more than once")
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
