# SPDX-License-Identifier: MIT
pathfinder_add_test(test_rl
  SOURCES all_headers.cpp crash_course.cpp environment.cpp q_table.cpp learners.cpp trainer.cpp value_iteration.cpp
    rewards.cpp greedy_stop.cpp robustness.cpp adaptation.cpp
  LABELS rl)

# Smoke tests of the pathfinder_qlearn program (examples/ is added before tests/, so the target
# exists here when the program is built).
function(pathfinder_qlearn_cli_tests)
  if(NOT TARGET pathfinder_qlearn)
    message(STATUS "pathfinder: pathfinder_qlearn smoke tests skipped (no pathfinder_qlearn target)")
    return()
  endif()
  set(qlearn $<TARGET_FILE:pathfinder_qlearn>)
  set(data "${PROJECT_SOURCE_DIR}/tests/rl/data")
  # Fixed seed 1: the study's defaults find the 7-step optimum of small.txt.
  add_test(NAME "pathfinder_qlearn: json" COMMAND ${qlearn} --map ${data}/small.txt --episodes 500 --seed 1 --json)
  set_tests_properties("pathfinder_qlearn: json" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "^\\{\"algorithm\": \"q-learning\", \"training_steps\": [1-9][0-9]*, \"episodes_trained\": 500, \"stopped_early\": false, \"train_ms\": [0-9.]+, \"success\": true, \"steps\": 7, \"return\": 1, \"optimal_steps\": 7\\}\n$")
  add_test(NAME "pathfinder_qlearn: value iteration" COMMAND ${qlearn} --map ${data}/small.txt
    --algorithm value-iteration --slip 0.1 --json)
  set_tests_properties("pathfinder_qlearn: value iteration" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "\"success\": true, \"steps\": 7, \"return\": 1, \"optimal_steps\": 7, \"v_start\": 0\\.9[0-9]+\\}")
  add_test(NAME "pathfinder_qlearn: render and early stop" COMMAND ${qlearn} --map ${data}/corridor.txt
    --algorithm sarsa --early-stop 10,0 --render)
  set_tests_properties("pathfinder_qlearn: render and early stop" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "episodes trained 20 \\(stopped early\\).*optimal steps    3\n.*S\\*\\*G")

  set(run_expect "${PROJECT_SOURCE_DIR}/cmake/PathfinderRunExpect.cmake")
  if(NOT EXISTS "${run_expect}")
    message(STATUS "pathfinder: pathfinder_qlearn exit-code tests skipped (no ${run_expect})")
    return()
  endif()
  # NAME|ARGS (separated by spaces, after --map small.txt)|stderr regex: each must exit with 2.
  foreach(case IN ITEMS
      "alpha_zero|--alpha 0|--alpha: must be in \\(0, 1\\], got 0"
      "alpha_large|--alpha 1.5|--alpha: must be in \\(0, 1\\]"
      "gamma|--gamma 1.01|--gamma: must be in \\[0, 1\\]"
      "epsilon|--epsilon0 -0.5|--epsilon0: must be in \\[0, 1\\]"
      "epsilon_nan|--epsilon0 nan|--epsilon0: 'nan' is not finite"
      "slip|--slip 1|--slip: must be in \\[0, 1\\)"
      "slip_nan|--slip NaN|--slip: 'NaN' is not finite"
      "zero_episodes|--episodes 0|--episodes: must be at least 1"
      "max_steps|--max-steps 0|--max-steps: must be in"
      "early_stop|--early-stop 20|--early-stop: expected WINDOW,TOLERANCE or off"
      "algorithm|--algorithm td-lambda|--algorithm: unknown value 'td-lambda'"
      "unknown_flag|--frobnicate|unknown flag '--frobnicate'"
      "blocked_start|--start 3,0|--start: \\(3, 0\\) is blocked"
      "wrong_shape|--load-q ${data}/corridor.qtable|corridor\\.qtable:2:8: table has 4 states where 20 were expected"
      "bad_map|--map ${data}/ragged.txt|ragged\\.txt:2:5: ragged row"
      "no_start|--map ${data}/no_start.txt|no_start\\.txt: the map has no start 'S' and no --start was given")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    set(name "${CMAKE_MATCH_1}")
    set(expected "${CMAKE_MATCH_3}")
    separate_arguments(args UNIX_COMMAND "--map ${data}/small.txt ${CMAKE_MATCH_2}")
    add_test(NAME "pathfinder_qlearn: ${name} exits 2"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=${qlearn} "-DARGS=${args}" -DEXPECT_CODE=2 "-DEXPECT_STDERR=${expected}"
        -P ${run_expect})
    set_tests_properties("pathfinder_qlearn: ${name} exits 2" PROPERTIES LABELS "rl;program")
  endforeach()
endfunction()

pathfinder_qlearn_cli_tests()
