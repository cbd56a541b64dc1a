# SPDX-License-Identifier: MIT
pathfinder_add_test(test_rl
  SOURCES all_headers.cpp crash_course.cpp environment.cpp q_table.cpp learners.cpp trainer.cpp value_iteration.cpp
    rewards.cpp greedy_stop.cpp robustness.cpp adaptation.cpp optimum.cpp observation.cpp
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
  # Fixed seed 1, the defaults (cost rewards, greedy early stopping): the 7-step optimum of
  # small.txt, found before the budget; 6 moves at -1 and the goal move at 0 give the return -6.
  add_test(NAME "pathfinder_qlearn: json" COMMAND ${qlearn} --map ${data}/small.txt --episodes 500 --seed 1 --json)
  set_tests_properties("pathfinder_qlearn: json" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "^\\{\"algorithm\": \"q-learning\", \"training_steps\": [1-9][0-9]*, \"episodes_trained\": [1-9][0-9]*, \"stopped_early\": true, \"train_ms\": [0-9.]+, \"success\": true, \"steps\": 7, \"return\": -6, \"optimal_steps\": 7, \"episodes_to_success\": [0-9]+, \"episodes_to_optimal\": [0-9]+\\}\n$")
  # 5000 episodes on the 20x20 study map: training ends when the greedy path is stable, not at
  # a success plateau and not at the budget (#10).
  add_test(NAME "pathfinder_qlearn: greedy early stop on 20x20" COMMAND ${qlearn}
    --map ${PROJECT_SOURCE_DIR}/data/maps/study_20x20.txt --episodes 5000 --json)
  set_tests_properties("pathfinder_qlearn: greedy early stop on 20x20" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "\"episodes_trained\": [1-4]?[0-9]?[0-9]?[0-9], \"stopped_early\": true, .*\"success\": true, \"steps\": 38, .*\"optimal_steps\": 38")
  add_test(NAME "pathfinder_qlearn: value iteration" COMMAND ${qlearn} --map ${data}/small.txt
    --algorithm value-iteration --rewards success --slip 0.1 --json)
  set_tests_properties("pathfinder_qlearn: value iteration" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "\"success\": true, \"steps\": 7, \"return\": 1, \"optimal_steps\": 7, \"v_start\": 0\\.9[0-9]+\\}")
  # #23: on the cliff (S and G joined by a row of hazards, Sutton and Barto's 12 x 4), the
  # optimum is the environment's: 13 steps around the hazards, value iteration's greedy path, not
  # the 11 of a walk through them.
  add_test(NAME "pathfinder_qlearn: cliff optimum is value iteration's" COMMAND ${qlearn} --map ${data}/cliff.txt
    --algorithm value-iteration)
  set_tests_properties("pathfinder_qlearn: cliff optimum is value iteration's" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "greedy success   yes\ngreedy steps     13\ngreedy return    -12\noptimal steps    13\n")
  # The defaults are the study's (#23, item 9) and solve a 15 x 15 serpentine at its BFS optimum
  # (112, the oracle). (The old defaults, epsilon0 1 and 1000 episodes, solve this one too: the
  # serpentine the issue names was not given.)
  add_test(NAME "pathfinder_qlearn: the defaults solve a serpentine map" COMMAND ${qlearn}
    --map ${data}/serpentine.txt)
  set_tests_properties("pathfinder_qlearn: the defaults solve a serpentine map" PROPERTIES LABELS "rl;program"
    PASS_REGULAR_EXPRESSION "greedy success   yes\ngreedy steps     112\n.*optimal steps    112\n")
  add_test(NAME "pathfinder_qlearn: render and early stop" COMMAND ${qlearn} --map ${data}/corridor.txt
    --algorithm sarsa --rewards success --greedy-stop off --early-stop 10,0 --render)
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
      "greedy_stop|--greedy-stop 50|--greedy-stop: expected EVERY,PATIENCE or off"
      "unsolvable_bump|--bump-extra 1|the rewards cannot be solved on .*small\\.txt with gamma 0\\.99: a bump \\(0\\) is worth more than a step \\(-1\\): staying forever beats arriving"
      "renamed_bump_flag|--bump-penalty 1|--bump-penalty was renamed --bump-extra \\(the same value: added to the step reward on a bump\\)"
      "terrain_weight|--terrain-weight 1e308|--terrain-weight: must be in \\[0, 1e\\+06\\], got 1e308"
      "duplicate_flag|--seed 1 --seed 2|--seed: given more than once"
      "preset|--rewards gold|--rewards: unknown value 'gold'"
      "algorithm|--algorithm td-lambda|--algorithm: unknown value 'td-lambda'"
      "unknown_flag|--frobnicate|unknown flag '--frobnicate'"
      "blocked_start|--start 3,0|--start: \\(3, 0\\) is blocked"
      "wrong_shape|--load-q ${data}/corridor.qtable|corridor\\.qtable:2:8: table has 4 states where 20 were expected"
      "bad_map|--map ${data}/ragged.txt|ragged\\.txt:2:5: ragged row"
      "no_start|--map ${data}/no_start.txt|no_start\\.txt: the map has no start 'S' and no --start was given"
      # #21: the readers and the program's memory under a budget.
      "dev_zero_q|--load-q /dev/zero|^/dev/zero:1:257: line is longer than 256 bytes, the most a Q-table line may hold"
      "dev_zero_map|--map /dev/zero|^/dev/zero:1:65538: line is longer than 65537 bytes"
      "nul_in_q|--load-q ${data}/nul.qtable|nul\\.qtable:3:3: '4\\\\x00junk' is not a finite number"
      "memory_budget|--max-memory 1k|small\\.txt:3: map has more cells than the limit of 8 \\(--max-memory at 128 bytes a cell\\)")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    set(name "${CMAKE_MATCH_1}")
    set(expected "${CMAKE_MATCH_3}")
    set(case_args "${CMAKE_MATCH_2}") # if(MATCHES) below overwrites CMAKE_MATCH_*
    if(case_args MATCHES "--map ")
      separate_arguments(args UNIX_COMMAND "${case_args}") # the case names its own map
    else()
      separate_arguments(args UNIX_COMMAND "--map ${data}/small.txt ${case_args}")
    endif()
    # Each exits 2 within 1 s and 64 MB of address space with one short message (#21).
    add_test(NAME "pathfinder_qlearn: ${name} exits 2"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=${qlearn} "-DARGS=${args}" -DEXPECT_CODE=2 "-DEXPECT_STDERR=${expected}"
        -DMAX_MB=64 -DMAX_SECONDS=1 -DMAX_STDERR=200 -DEXPECT_EMPTY_STDOUT=ON -P ${run_expect})
    set_tests_properties("pathfinder_qlearn: ${name} exits 2" PROPERTIES LABELS "rl;program")
  endforeach()
endfunction()

pathfinder_qlearn_cli_tests()

# The DQN tests (Eigen only) live in their own folder.
add_subdirectory(dqn)
