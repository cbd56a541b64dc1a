# SPDX-License-Identifier: MIT
# The DQN headers need Eigen: without it these tests are not built.
if(NOT TARGET Eigen3::Eigen)
  message(STATUS "pathfinder: test_dqn skipped (no Eigen3)")
  return()
endif()
pathfinder_add_test(test_dqn
  SOURCES observation.cpp mlp.cpp dqn.cpp conv_front.cpp allocations.cpp
  LABELS rl dqn RUNS_LONG)
# The counting operator new stays in its own translation unit (see the file), unity build or not.
set_source_files_properties(allocations.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Smoke tests of pathfinder_dqn (examples/ is added before tests/).
if(TARGET pathfinder_dqn)
  set(dqn $<TARGET_FILE:pathfinder_dqn>)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/dqn_smoke")
  set(run_expect "${PROJECT_SOURCE_DIR}/cmake/PathfinderRunExpect.cmake")
  add_test(NAME "pathfinder_dqn: train" COMMAND ${dqn} train --size 8 --density 0.1,0.2 --train-maps 5
    --map-seed 1 --seed 1 --steps 2000 --eval-period 1000 --window 3 --hidden 16 --minutes 5 --out ${out})
  set_tests_properties("pathfinder_dqn: train" PROPERTIES LABELS "rl;dqn;program" FIXTURES_SETUP dqn_weights
    PASS_REGULAR_EXPRESSION "trained 2000 environment steps, 1001 updates")
  add_test(NAME "pathfinder_dqn: eval json" COMMAND ${dqn} eval --weights ${out}/weights.txt --size 8
    --density 0.1,0.2 --test-maps 5 --map-seed 9 --json)
  set_tests_properties("pathfinder_dqn: eval json" PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_weights
    PASS_REGULAR_EXPRESSION "^\\{\"success_rate\":[0-9.e-]+,\"mean_excess\":([0-9.e-]+|null),\"episodes\":20,\"astar_success_rate\":1\\.0,")
  # The visits encoder with loop breaking: eval reads the encoder from the weights file's header.
  add_test(NAME "pathfinder_dqn: train visits" COMMAND ${dqn} train --size 8 --density 0.1,0.2 --train-maps 5
    --map-seed 1 --seed 1 --steps 2000 --eval-period 1000 --window 3 --hidden 16 --minutes 5
    --observation visits --loop-penalty 0.5 --out ${out}v)
  set_tests_properties("pathfinder_dqn: train visits" PROPERTIES LABELS "rl;dqn;program" FIXTURES_SETUP dqn_visit_weights
    PASS_REGULAR_EXPRESSION "trained 2000 environment steps, 1001 updates")
  add_test(NAME "pathfinder_dqn: eval visits json" COMMAND ${dqn} eval --weights ${out}v/weights.txt --size 8
    --density 0.1,0.2 --test-maps 5 --map-seed 9 --loop-penalty 0.5 --json)
  set_tests_properties("pathfinder_dqn: eval visits json" PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_visit_weights
    PASS_REGULAR_EXPRESSION "^\\{\"success_rate\":[0-9.e-]+,\"mean_excess\":([0-9.e-]+|null),\"episodes\":20,\"astar_success_rate\":1\\.0,")
  # A convolutional front over the visits encoder's planes: eval reads the front from the header.
  add_test(NAME "pathfinder_dqn: train conv" COMMAND ${dqn} train --size 8 --density 0.1,0.2 --train-maps 5
    --map-seed 1 --seed 1 --steps 2000 --eval-period 1000 --window 3 --hidden 16 --minutes 5
    --observation visits --conv-filters 2 --out ${out}c)
  set_tests_properties("pathfinder_dqn: train conv" PROPERTIES LABELS "rl;dqn;program" FIXTURES_SETUP dqn_conv_weights
    PASS_REGULAR_EXPRESSION "trained 2000 environment steps, 1001 updates")
  add_test(NAME "pathfinder_dqn: eval conv json" COMMAND ${dqn} eval --weights ${out}c/weights.txt --size 8
    --density 0.1,0.2 --test-maps 5 --map-seed 9 --json)
  set_tests_properties("pathfinder_dqn: eval conv json" PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_conv_weights
    PASS_REGULAR_EXPRESSION "^\\{\"success_rate\":[0-9.e-]+,\"mean_excess\":([0-9.e-]+|null),\"episodes\":20,\"astar_success_rate\":1\\.0,.*\"encoder\":\"visits 3\"")
  add_test(NAME "pathfinder_dqn: a conv front wider than the window is refused"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
      "-DARGS=train^--size^8^--train-maps^5^--window^3^--observation^visits^--conv-filters^2^--conv-kernel^5^--out^${out}cw"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=--conv-filters 2 --conv-kernel 5: expected filters in \\[1, 256\\] and an odd kernel in \\[1, 9\\] no wider than --window 3"
      -P ${run_expect})
  # A program test: the sanitize preset, which builds no program, leaves it out by this label.
  set_tests_properties("pathfinder_dqn: a conv front wider than the window is refused" PROPERTIES
    LABELS "rl;dqn;program")
  # The lookahead encoder (the default), named in the weights file.
  add_test(NAME "pathfinder_dqn: train lookahead" COMMAND ${dqn} train --size 8 --density 0.1,0.2 --train-maps 5
    --map-seed 1 --seed 1 --steps 2000 --eval-period 1000 --window 3 --hidden 16 --minutes 5
    --observation lookahead --loop-penalty 0.05 --out ${out}n)
  set_tests_properties("pathfinder_dqn: train lookahead" PROPERTIES LABELS "rl;dqn;program" FIXTURES_SETUP dqn_lookahead_weights
    PASS_REGULAR_EXPRESSION "trained 2000 environment steps, 1001 updates")
  add_test(NAME "pathfinder_dqn: eval lookahead json" COMMAND ${dqn} eval --weights ${out}n/weights.txt --size 8
    --density 0.1,0.2 --test-maps 5 --map-seed 9 --json)
  set_tests_properties("pathfinder_dqn: eval lookahead json" PROPERTIES LABELS "rl;dqn;program"
    FIXTURES_REQUIRED dqn_lookahead_weights
    PASS_REGULAR_EXPRESSION "^\\{\"success_rate\":[0-9.e-]+,\"mean_excess\":([0-9.e-]+|null),\"episodes\":20,\"astar_success_rate\":1\\.0,")
  # The lookahead rule with a window that covers the whole 8 x 8 map from every cell (17): no
  # exits, so the lookahead values follow BFS distances and every episode is A*'s length.
  add_test(NAME "pathfinder_dqn: eval lookahead-only whole-map view is optimal" COMMAND ${dqn} eval --lookahead-only
    --window 17 --size 8 --density 0.1,0.2 --test-maps 5 --map-seed 9 --json)
  set_tests_properties("pathfinder_dqn: eval lookahead-only whole-map view is optimal" PROPERTIES LABELS "rl;dqn;program"
    PASS_REGULAR_EXPRESSION "^\\{\"success_rate\":1\\.0,\"mean_excess\":0\\.0,\"episodes\":20,\"astar_success_rate\":1\\.0,")
  # The generalisation experiment, small: it also reports the lookahead rule alone.
  add_test(NAME "pathfinder_dqn: experiment lookahead" COMMAND ${dqn} experiment --size 8 --density 0.1,0.2
    --train-maps 5 --map-seed 1 --seed 1 --steps 1000 --eval-period 500 --window 3 --hidden 16 --minutes 5
    --observation lookahead --test-maps 3 --episodes 6 --tabular-tasks 2 --tabular-cap 50)
  set_tests_properties("pathfinder_dqn: experiment lookahead" PROPERTIES LABELS "rl;dqn;program"
    PASS_REGULAR_EXPRESSION "[|] lookahead rule [(]BFS over the 3 x 3 view, no network[)] [|] none [(]no learning[)] [|] [0-9.]+ [|]")
  # --paths draws the worst episodes; the replay inside checks it matches the evaluation.
  add_test(NAME "pathfinder_dqn: eval paths" COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
    "-DARGS=eval;--weights;${out}v/weights.txt;--size;8;--density;0.1,0.2;--test-maps;5;--map-seed;9;--json;--paths;${out}/paths.txt;--path-count;3"
    -DPATHS=${out}/paths.txt -DCOUNT=3 -DSIZE=8 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_paths.cmake)
  set_tests_properties("pathfinder_dqn: eval paths" PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_visit_weights)
  # Honest evaluation (#24): eval reads train.json and refuses maps the weights were trained or
  # validated on; by default it picks the first of map seeds 1000, 2000, ... whose set shares no
  # map with training. The training here used map seed 1 with 5 maps per stage, so the first 5
  # maps of --map-seed 1 are its target stage's training maps.
  add_test(NAME "pathfinder_dqn: eval refuses the training maps (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
      "-DARGS=eval^--weights^${out}v/weights.txt^--map-seed^1^--test-maps^5"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=eval: 5 of the 5 maps of --map-seed 1 \\(--size 8, --density 0\\.1,0\\.2\\) are maps the weights were trained or validated on \\(.*train\\.json: map seed 1, three curriculum stages\\)"
      -P ${run_expect})
  add_test(NAME "pathfinder_dqn: eval scores the training maps when asked (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
      "-DARGS=eval^--weights^${out}v/weights.txt^--map-seed^1^--test-maps^5^--allow-training-maps"
      -DEXPECT_CODE=0 "-DEXPECT_STDOUT=evaluation maps 5 \\(8x8, density 0\\.1,0\\.2, map seed 1; 5 of them training or validation maps of .*\"map_seed\":1,\"maps_checked_against_training\":true,\"training_maps_in_set\":5,"
      -P ${run_expect})
  # The default set: map seed 1000, none of its maps a training map, and the training's map
  # settings (8 x 8, density 0.1-0.2) without naming them.
  add_test(NAME "pathfinder_dqn: eval's default maps are unseen (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} "-DARGS=eval^--weights^${out}v/weights.txt^--test-maps^5"
      -DEXPECT_CODE=0 "-DEXPECT_STDOUT=unseen maps 5 \\(8x8, density 0\\.1,0\\.2, map seed 1000; none of them a training or validation map of .*\"map_seed\":1000,\"maps_checked_against_training\":true,\"training_maps_in_set\":0,"
      -P ${run_expect})
  add_test(NAME "pathfinder_dqn: weights without their training record (#24)"
    COMMAND ${CMAKE_COMMAND} -E copy ${out}v/weights.txt ${out}_alone/weights.txt)
  set_tests_properties("pathfinder_dqn: weights without their training record (#24)" PROPERTIES
    LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_visit_weights FIXTURES_SETUP dqn_alone)
  add_test(NAME "pathfinder_dqn: eval without a training record is refused (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} "-DARGS=eval^--weights^${out}_alone/weights.txt^--size^6^--test-maps^2"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=eval: no train\\.json next to .*_alone/weights\\.txt, so eval cannot check that its maps are unseen"
      -P ${run_expect})
  # A training record that names another encoder than the weights: refused with both named.
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/other_encoder.json"
    "{\"curriculum\": false, \"settings\": {\"observation\": \"lookahead\", \"window\": 3, \"loop_penalty\": 0.5}}")
  add_test(NAME "pathfinder_dqn: eval refuses a record of another encoder (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
      "-DARGS=eval^--weights^${out}v/weights.txt^--train-record^${CMAKE_CURRENT_BINARY_DIR}/other_encoder.json"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=weights\\.txt: the weights are for encoder 'visits 3' where their training record .*other_encoder\\.json names 'lookahead 3'"
      -P ${run_expect})
  set_tests_properties("pathfinder_dqn: eval refuses a record of another encoder (#24)"
    PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_visit_weights)
  set_tests_properties("pathfinder_dqn: eval refuses the training maps (#24)"
    "pathfinder_dqn: eval scores the training maps when asked (#24)"
    "pathfinder_dqn: eval's default maps are unseen (#24)"
    PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_visit_weights)
  set_tests_properties("pathfinder_dqn: eval without a training record is refused (#24)"
    PROPERTIES LABELS "rl;dqn;program" FIXTURES_REQUIRED dqn_alone)
  add_test(NAME "pathfinder_dqn: eval penalty from train.json" COMMAND ${dqn} eval --weights ${out}v/weights.txt
    --size 8 --density 0.1,0.2 --test-maps 5 --map-seed 9)
  set_tests_properties("pathfinder_dqn: eval penalty from train.json" PROPERTIES LABELS "rl;dqn;program"
    FIXTURES_REQUIRED dqn_visit_weights PASS_REGULAR_EXPRESSION "loop penalty +0.5 \\(from train.json\\)")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_a_q_network.txt" "pathfinder-mlp 1 float\nsizes 2 1\nlayer 1\n0.5 0.25\n0\n")
  foreach(case IN ITEMS
      "unknown_flag|eval --weights x --frobnicate|pathfinder_dqn: unknown flag '--frobnicate' \\(see --help\\)"
      "density|train --out ${out}2 --density 0.3,0.1|--density: need 0 <= LO <= HI < 0.9, got '0.3,0.1'"
      "size|train --out ${out}2 --size 1|--size: must be in \\[3, 1024\\], got 1"
      "missing_weights|eval --weights ${out}/nope.txt|nope\\.txt: no such file"
      "not_a_q_network|eval --weights ${CMAKE_CURRENT_BINARY_DIR}/not_a_q_network.txt|not_a_q_network\\.txt:1: the weights name no observation encoder"
      "same_map_seed|experiment --map-seed 4 --test-map-seed 4|--test-map-seed: must differ from --map-seed"
      "loop_penalty|train --out ${out}2 --loop-penalty -1|--loop-penalty: must be in \\[0, 1000\\]"
      "observation|train --out ${out}2 --observation trail|--observation: expected standard, visits or lookahead, got 'trail'"
      "observation_renamed|train --out ${out}2 --observation planned|--observation: expected standard, visits or lookahead, got 'planned' \\(the planned layout is now named lookahead\\)"
      "observation_removed|train --out ${out}2 --observation foveated|--observation: expected standard, visits or lookahead, got 'foveated'"
      "removed_option|train --out ${out}2 --n-step 3|--n-step"
      "lookahead_window|train --out ${out}2 --observation lookahead --window 1|--observation lookahead: needs a window of at least 3"
      "lookahead_only_window|eval --lookahead-only --window 1|--lookahead-only: needs an odd --window in \\[3, 63\\], got 1"
      "lookahead_only_and_weights|eval --lookahead-only --weights ${out}/nope.txt|eval: give exactly one of --weights FILE and --lookahead-only"
      "no_weights|eval --size 8|eval: give exactly one of --weights FILE and --lookahead-only"
      "window_with_weights|eval --weights ${out}/nope.txt --window 5|--window: only with --lookahead-only"
      "path_count|eval --weights ${out}/nope.txt --paths ${out}/p.txt --path-count 0|--path-count: must be at least 1")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    set(name "${CMAKE_MATCH_1}")
    set(expected "${CMAKE_MATCH_3}")
    separate_arguments(args UNIX_COMMAND "${CMAKE_MATCH_2}")
    add_test(NAME "pathfinder_dqn: ${name} exits 2"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} "-DARGS=${args}" -DEXPECT_CODE=2 "-DEXPECT_STDERR=${expected}"
        -P ${run_expect})
    set_tests_properties("pathfinder_dqn: ${name} exits 2" PROPERTIES LABELS "rl;dqn;program")
  endforeach()
  # Issue #21: every input and flag under a budget, the shared command line, weights files with
  # an end marker and a checksum. Each case exits as stated within 1 s and 64 MB of address
  # space with one message of at most 200 bytes (the budget is checked before any allocation).
  set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(bin "${CMAKE_CURRENT_BINARY_DIR}")
  file(WRITE "${bin}/declares_20000.txt" "pathfinder-mlp 1 float\nsizes 20000 20000 4\nlayer 1\n0\n")
  string(REPEAT " 4096" 64 deep_layers)
  file(WRITE "${bin}/declares_64x4096.txt" "pathfinder-mlp 1 float\nsizes 31${deep_layers} 4\nlayer 1\n0\n")
  file(WRITE "${bin}/declares_100000.txt" "pathfinder-mlp 1 float\nsizes 100000 100000 4\n")
  string(REPEAT "a" 100000 long_token)
  set(eval_args "--size^6^--test-maps^2")
  set(train_small "train^--size^6^--window^3^--hidden^8^--steps^2000^--observation^standard")
  foreach(case IN ITEMS
      "weights declaring 20000 x 20000|2|eval^--weights^${bin}/declares_20000.txt^${eval_args}|declares_20000\\.txt:2: a network of sizes 20000-20000-4 needs 12\\.8 GB, above the memory budget of 1\\.1 GB \\(raise it with --max-memory\\)"
      "weights declaring 64 layers of 4096|2|eval^--weights^${bin}/declares_64x4096.txt^${eval_args}|declares_64x4096\\.txt:2: a network of sizes 31-4096x64-4 needs 33\\.8 GB"
      "weights declaring 100000 x 100000|2|eval^--weights^${bin}/declares_100000.txt^${eval_args}|declares_100000\\.txt:2: a network of sizes 100000-100000-4 needs"
      "weights /dev/zero|2|eval^--weights^/dev/zero^${eval_args}|/dev/zero:1: not a pathfinder network file"
      "weights with a NUL inside a size|2|eval^--weights^${data}/sizes_nul.txt^${eval_args}|sizes_nul\\.txt:2: layer size '31\\\\x00junk' is not an integer"
      "weights garbage after a blank line|2|eval^--weights^${data}/v1_garbage_after_blank.txt^${eval_args}|v1_garbage_after_blank\\.txt:10: unexpected text after the last layer"
      "weights changed|2|eval^--weights^${data}/v2_changed.txt^${eval_args}|v2_changed\\.txt:9: checksum mismatch"
      "weights cut inside the last number|2|eval^--weights^${data}/v2_cut.txt^${eval_args}|v2_cut\\.txt:9: checksum mismatch"
      "weights of format 1 are refused saying how to regenerate them|2|eval^--weights^${data}/v1_window1.txt^${eval_args}^--allow-training-maps|v1_window1\\.txt:1: the weights name no observation encoder \\(format 1 or 2\\); retrain with pathfinder_dqn train \\(format 3\\)"
      "weights of format 2 are refused saying how to regenerate them|2|eval^--weights^${data}/v2_bom.txt^${eval_args}^--allow-training-maps|v2_bom\\.txt:1: the weights name no observation encoder"
      "replay 30000000|2|${train_small}^--replay^30000000^--out^${bin}/budget|--replay 30000000 \\(at --window 3, 254 bytes a transition\\) needs 7\\.6 GB, above the memory budget of 1\\.1 GB \\(raise it with --max-memory\\)"
      "replay 1e12|2|${train_small}^--replay^1e12^--out^${bin}/budget|--replay: '1e12' is not a value this option takes \\(see --help\\)"
      "renamed bump flag|2|train^--bump-penalty^1^--out^${bin}/budget|--bump-penalty was renamed --bump-extra \\(the same value: added to the step reward on a bump\\)"
      "replay 10^12|2|${train_small}^--replay^1000000000000^--out^${bin}/budget|--replay 1000000000000 \\(at --window 3, 254 bytes a transition\\) needs 254\\.0 TB"
      "window 63 with the default replay|2|train^--window^63^--steps^300^--out^${bin}/budget|--replay 200000 \\(at --window 63, 127\\.1 kB a transition\\) needs 25\\.4 GB"
      "replay above a lowered budget|2|${train_small}^--replay^300000^--max-memory^50M^--out^${bin}/budget|--replay 300000 .* needs 76\\.2 MB, above the memory budget of 52\\.4 MB"
      "test maps above the budget|2|eval^--lookahead-only^--window^5^--size^1000^--test-maps^10000|--test-maps 10000 of --size 1000 needs 40\\.2 GB"
      "version|0|--version|^$"
      "curriculum twice|2|train^--out^${bin}/budget^--curriculum^--curriculum|--curriculum: given more than once \\(see --help\\)"
      "json twice|2|eval^--lookahead-only^--json^--json|--json: given more than once \\(see --help\\)"
      "100 KB flag value|2|train^--out^${bin}/budget^--size^${long_token}|--size: a value of 100000 bytes is too long"
      "100 KB density|2|train^--out^${bin}/budget^--density^${long_token}|--density: a value of 100000 bytes is too long \\('a+\\.\\.\\.'\\)"
      "100 KB token|2|train^--out^${bin}/budget^${long_token}|unknown argument 'aaaa[a]*\\.\\.\\.'"
      "100 KB weights name|2|eval^--weights^${long_token}^${eval_args}|\\.\\.\\.aaaa[a]*: no such file"
      "unwritable --out|1|train^--size^6^--steps^10^--out^/proc/pathfinder_dqn_nope|--out: cannot create the directory '/proc/pathfinder_dqn_nope'"
      "unwritable --csv|1|eval^--lookahead-only^--window^3^--size^6^--test-maps^2^--csv^/proc/pathfinder_dqn_nope/e.csv|/proc/pathfinder_dqn_nope/e\\.csv")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    set(name "${CMAKE_MATCH_1}")
    set(code "${CMAKE_MATCH_2}")
    set(args "${CMAKE_MATCH_3}")
    set(expected "${CMAKE_MATCH_4}")
    add_test(NAME "pathfinder_dqn: ${name} (#21)"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} "-DARGS=${args}" -DEXPECT_CODE=${code} "-DEXPECT_STDERR=${expected}"
        -DMAX_MB=64 -DMAX_SECONDS=1 -DMAX_STDERR=200 -P ${run_expect})
    set_tests_properties("pathfinder_dqn: ${name} (#21)" PROPERTIES LABELS "rl;dqn;program")
  endforeach()
  # A raised budget lets the same kind of setting run (a small case: 76.5 MB of replay).
  add_test(NAME "pathfinder_dqn: replay within a raised budget (#21)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
      "-DARGS=train^--size^6^--window^3^--hidden^8^--replay^300000^--max-memory^200M^--steps^300^--eval-period^300^--train-maps^2^--validation-maps^2^--validation-episodes^4^--unseen-maps^2^--out^${bin}/budget_raised"
      -DEXPECT_CODE=0 "-DEXPECT_STDOUT=trained 300 environment steps" -P ${run_expect})
  set_tests_properties("pathfinder_dqn: replay within a raised budget (#21)" PROPERTIES LABELS "rl;dqn;program")
  # --help and --version print on stdout and exit 0.
  add_test(NAME "pathfinder_dqn: --version prints like the other programs (#21)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} -DARGS=--version -DEXPECT_CODE=0 "-DEXPECT_STDOUT=^pathfinder [0-9]+\\.[0-9]+\\.[0-9]+"
      -P ${run_expect})
  add_test(NAME "pathfinder_dqn: train --help (#21)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} -DARGS=train^--help -DEXPECT_CODE=0 "-DEXPECT_STDOUT=--max-memory BYTES"
      -P ${run_expect})
  set_tests_properties("pathfinder_dqn: --version prints like the other programs (#21)" "pathfinder_dqn: train --help (#21)"
    PROPERTIES LABELS "rl;dqn;program")
  # eval with no successful episode (a step cap of 1 on maps whose pairs are at least 3 apart):
  # the mean excess is n/a, not 0.00 %, and null in JSON; the success interval stays in [0, 1].
  add_test(NAME "pathfinder_dqn: eval without a success prints n/a (#21)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} -DARGS=eval^--lookahead-only^--window^3^--size^6^--test-maps^3^--max-steps^1
      -DEXPECT_CODE=0 "-DEXPECT_STDOUT=mean excess over A\\* n/a \\(no successful episode\\).*\"mean_excess\":null.*\"success_ci95_over_maps\":\\[0\\.0,0\\.[0-9]+\\]"
      -P ${run_expect})
  # train's defaults are the recipe of record (#24): the eleven flags of the earlier recipe are
  # the defaults, and --no-curriculum trains the target stage alone.
  add_test(NAME "pathfinder_dqn: train's defaults are the recipe of record (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} -DARGS=train^--help -DEXPECT_CODE=0
      "-DEXPECT_STDOUT=--size INT=20.*--density TEXT=0\\.15,0\\.25.*--max-steps UINT=0 +episode step cap \\(0: 5 N\\).*--train-maps UINT=200.*--minutes FLOAT=30.*--cpu-minutes FLOAT=10.*--observation TEXT=lookahead.*--steps UINT=800000.*--curriculum,--no-curriculum.*--gamma FLOAT=0\\.95.*--replay UINT=200000.*--epsilon-steps UINT=80000.*--loop-penalty FLOAT=0\\.05"
      -P ${run_expect})
  add_test(NAME "pathfinder_dqn: train --no-curriculum trains the target stage alone (#24)"
    COMMAND ${dqn} train --size 8 --train-maps 3 --steps 1200 --eval-period 600 --window 3 --hidden 8
      --no-curriculum --out ${out}nc)
  set_tests_properties("pathfinder_dqn: train's defaults are the recipe of record (#24)"
    "pathfinder_dqn: train --no-curriculum trains the target stage alone (#24)"
    PROPERTIES LABELS "rl;dqn;program")
  set_tests_properties("pathfinder_dqn: train --no-curriculum trains the target stage alone (#24)"
    PROPERTIES PASS_REGULAR_EXPRESSION "final validation success [0-9.]+ \\(stage 1 of 1\\)")
  # The lookahead rule alone takes the recipe's loop penalty unless given one (#24).
  add_test(NAME "pathfinder_dqn: eval lookahead-only takes the recipe's loop penalty (#24)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn} -DARGS=eval^--lookahead-only^--window^3^--size^6^--test-maps^2
      -DEXPECT_CODE=0 "-DEXPECT_STDOUT=encoder +lookahead 3\nloop penalty +0\\.05\n" -P ${run_expect})
  set_tests_properties("pathfinder_dqn: eval lookahead-only takes the recipe's loop penalty (#24)"
    PROPERTIES LABELS "rl;dqn;program")
  add_test(NAME "pathfinder_dqn: eval success interval within [0, 1] (#21)"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${dqn}
      -DARGS=eval^--lookahead-only^--window^17^--size^8^--density^0.1,0.2^--test-maps^5^--map-seed^9
      -DEXPECT_CODE=0 "-DEXPECT_STDOUT=lookahead success +1\\.000  \\(95% CI \\[0\\.[0-9]+, 1\\.000\\]: Wilson score interval"
      -P ${run_expect})
  set_tests_properties("pathfinder_dqn: eval without a success prints n/a (#21)" "pathfinder_dqn: eval success interval within [0, 1] (#21)"
    PROPERTIES LABELS "rl;dqn;program")
endif()
