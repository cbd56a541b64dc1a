# SPDX-License-Identifier: MIT
# Tests of the study application (its library, examples/study/src) and of the pathfinder_study
# program.
if(NOT TARGET pathfinder_study_app)
  message(STATUS "pathfinder: study tests skipped (the study application is not built)")
  return()
endif()

pathfinder_add_test(test_study
  SOURCES all_headers.cpp study_file.cpp runs.cpp runner.cpp maps.cpp svg.cpp xml_check.cpp report_tex.cpp
  LIBRARIES pathfinder_study_app
  LABELS study)
target_compile_definitions(test_study PRIVATE PATHFINDER_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/figures")

# End-to-end tests of pathfinder_study in --quick mode (seconds each); examples/ is added
# before tests/, so the program's target exists here when it is built.
function(pathfinder_study_cli_tests)
  if(NOT TARGET pathfinder_study)
    message(STATUS "pathfinder: pathfinder_study end-to-end tests skipped (no pathfinder_study target)")
    return()
  endif()
  set(dir "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
  set(work "${CMAKE_CURRENT_BINARY_DIR}/study_e2e")
  foreach(check IN ITEMS files threads shards resume study_file)
    add_test(NAME "pathfinder_study: ${check}"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:pathfinder_study> -DCHECK=${check}
        "-DWORK=${work}/${check}" "-DDATA=${dir}/data" "-DREFERENCE=${work}/files/out"
        -P "${dir}/check_study.cmake")
    # COST: these run whole studies, so a fresh ctest run starts them early.
    set_tests_properties("pathfinder_study: ${check}" PROPERTIES LABELS "study;program" COST 20)
  endforeach()
  # The files check's output is the reference the thread, shard and resume checks compare with.
  # (study_quick_figures: the SVG layout check below reads its figures.)
  set_tests_properties("pathfinder_study: files" PROPERTIES FIXTURES_SETUP "study_reference;study_quick_figures"
    COST 40)
  set_tests_properties("pathfinder_study: threads" "pathfinder_study: shards" "pathfinder_study: resume"
    PROPERTIES FIXTURES_REQUIRED study_reference)

  # Two SIGINTs 50 ms apart, then --resume: the same files as an uninterrupted study (#13).
  find_program(PATHFINDER_BASH bash)
  if(PATHFINDER_BASH AND NOT WIN32)
    add_test(NAME "pathfinder_study: two SIGINTs, then --resume"
      COMMAND ${PATHFINDER_BASH} "${dir}/interrupt.sh" sigint2 $<TARGET_FILE:pathfinder_study> "${work}/interrupt"
        "${dir}/data/quick.toml" --seeds 12)
    set_tests_properties("pathfinder_study: two SIGINTs, then --resume" PROPERTIES LABELS "study;program" TIMEOUT 600)
    # kill -9 mid-study, then --resume: the journal alone carries the finished runs (#13, item 4).
    add_test(NAME "pathfinder_study: kill -9, then --resume"
      COMMAND ${PATHFINDER_BASH} "${dir}/interrupt.sh" kill9 $<TARGET_FILE:pathfinder_study> "${work}/kill9"
        "${dir}/data/quick.toml" --seeds 12)
    set_tests_properties("pathfinder_study: kill -9, then --resume" PROPERTIES LABELS "study;program" TIMEOUT 600)
    # --out naming a file, under a file, or in a read-only directory: exit 2 before the first run,
    # naming the destination and the system's reason (#13, item 5).
    add_test(NAME "pathfinder_study: an unwritable --out exits 2 before the first run"
      COMMAND ${PATHFINDER_BASH} "${dir}/unwritable_out.sh" $<TARGET_FILE:pathfinder_study> "${work}/unwritable"
        "${dir}/data/quick.toml")
    set_tests_properties("pathfinder_study: an unwritable --out exits 2 before the first run" PROPERTIES
      LABELS "study;program" TIMEOUT 300 SKIP_RETURN_CODE 77)
    # A write that fails mid-study (the file-size limit standing in for a full disk), then --resume.
    add_test(NAME "pathfinder_study: a failed journal write, then --resume"
      COMMAND ${PATHFINDER_BASH} "${dir}/full_disk.sh" $<TARGET_FILE:pathfinder_study> "${work}/full_disk"
        "${dir}/data/quick.toml" --seeds 12)
    set_tests_properties("pathfinder_study: a failed journal write, then --resume" PROPERTIES LABELS "study;program" TIMEOUT 600)
    # Any journal file cut at any byte (the bytes around its header and end, and 3 positions
    # drawn with a fixed seed), or a value edited in it, then --resume: the uninterrupted
    # study's files, byte for byte (#21, item 4). Three random cuts a file, not eight: with the
    # seven run files of the four run kinds the test was a quarter of ctest's time;
    # test_study's "journal: a journal file cut at every byte" covers every byte in-process.
    add_test(NAME "pathfinder_study: a journal cut at any byte, then --resume"
      COMMAND ${PATHFINDER_BASH} "${dir}/truncate_journal.sh" $<TARGET_FILE:pathfinder_study> "${work}/truncate" 3
        "${dir}/data/quick.toml" --seeds 2)
    set_tests_properties("pathfinder_study: a journal cut at any byte, then --resume" PROPERTIES LABELS "study;program"
      TIMEOUT 600 COST 30)
    # merge and flags before positionals, merge's unfinished-journal guard, another study into
    # the same directory, a 10^8-episode budget (#21, items 6, 9, 13, 2).
    add_test(NAME "pathfinder_study: output directories and budgets"
      COMMAND ${PATHFINDER_BASH} "${dir}/outputs.sh" $<TARGET_FILE:pathfinder_study> "${work}/outputs" "${dir}/data")
    set_tests_properties("pathfinder_study: output directories and budgets" PROPERTIES LABELS "study;program"
      TIMEOUT 600 COST 20)
  endif()

  set(run_expect "${PROJECT_SOURCE_DIR}/cmake/PathfinderRunExpect.cmake")
  # NAME|ARGS (separated by ^)|stderr regex: each must exit with 2 before any work.
  foreach(case IN ITEMS
      "bad_study_file|${dir}/data/bad_alpha.toml|bad_alpha\\.toml:3: alpha: 0 is outside \\(0, 1\\]"
      "missing_study_file|${dir}/data/no_such_study.txt|no_such_study\\.txt: cannot open the study file"
      "unsolvable_rewards|${dir}/data/bad_cost_rewards.toml|tiny\\.txt: rewards custom \\(goal 0, step -1, bump 0\\) with gamma 0\\.99: the optimal policy never reaches the goal"
      "bad_reward|${dir}/data/bad_reward.toml|bad_reward\\.toml:2: goal_reward: 1e\\+308 is outside \\[-1e\\+06, 1e\\+06\\]"
      "missing_map|${dir}/data/bad_missing_map.toml|bad_missing_map\\.toml:2: maps: map file '.*nowhere\\.txt' not found"
      "unknown_flag|--frobnicate|unknown flag '--frobnicate'"
      "bad_shard|--shard^3/2|--shard: expected K/N with 1 <= K <= N, got '3/2'"
      "zero_threads|--threads^0|--threads: must be in \\[1, 4096\\]"
      "merge_not_an_output|merge^${dir}/data|merge: .*data is not a pathfinder_study output")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    add_test(NAME "pathfinder_study: ${CMAKE_MATCH_1} exits 2"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:pathfinder_study> "-DARGS=${CMAKE_MATCH_2}^--out^${work}/never"
        -DEXPECT_CODE=2 "-DEXPECT_STDERR=${CMAKE_MATCH_3}" -P ${run_expect})
    set_tests_properties("pathfinder_study: ${CMAKE_MATCH_1} exits 2" PROPERTIES LABELS "study;program")
  endforeach()
  # The reproducers of #21: exit 2 within 1 s and 64 MiB, one short message naming the file and,
  # for a budget, the flag that raises it.
  foreach(case IN ITEMS
      "empty_study_file|${dir}/data/empty.toml|empty\\.toml: the study file is empty"
      "dev_zero_study_file|/dev/zero|/dev/zero: is larger than the 16777216 bytes a study file may hold"
      "huge_budget|${dir}/data/huge_budget.toml|huge_budget\\.toml: the study \\(episodes up to 1000000000000 with a greedy check every 50\\) needs .* \\(raise it with --max-memory\\)"
      "long_budget_default_memory|${dir}/data/long_budget.toml|long_budget\\.toml: the study \\(episodes up to 100000000 with a greedy check every 50\\) needs [0-9]+ bytes, above the memory budget of 1073741824 bytes \\(raise it with --max-memory\\)")
    string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" _ "${case}")
    add_test(NAME "pathfinder_study: ${CMAKE_MATCH_1} exits 2 within 1 s and 64 MB"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:pathfinder_study> "-DARGS=${CMAKE_MATCH_2}^--out^${work}/never"
        -DEXPECT_CODE=2 "-DEXPECT_STDERR=${CMAKE_MATCH_3}" -DMAX_MB=64 -DMAX_SECONDS=1 -DMAX_STDERR=250 -P ${run_expect})
    set_tests_properties("pathfinder_study: ${CMAKE_MATCH_1} exits 2 within 1 s and 64 MB" PROPERTIES LABELS "study;program")
  endforeach()
endfunction()

pathfinder_study_cli_tests()

# Every SVG the quick study writes keeps its text on the canvas and off other text (docs/figures.md).
if(TARGET pathfinder_study)
  add_test(NAME "study figures: the layout of every SVG of pathfinder_study --quick" COMMAND test_study "[files]")
  set_tests_properties("study figures: the layout of every SVG of pathfinder_study --quick" PROPERTIES
    ENVIRONMENT "PATHFINDER_CHECK_FIGURES=${CMAKE_CURRENT_BINARY_DIR}/study_e2e/files/out/figures"
    FIXTURES_REQUIRED study_quick_figures LABELS "study;program")
  # ... and rendered with rsvg-convert, nothing is cut off (on the pixels): skipped, visibly,
  # where rsvg-convert (librsvg2-bin) is not installed. The self-test shows the check can fail.
  find_program(PATHFINDER_BASH bash)
  if(PATHFINDER_BASH AND NOT WIN32)
    set(rendered "study figures: every SVG of pathfinder_study --quick rendered with rsvg-convert, nothing cut off")
    add_test(NAME "${rendered}"
      COMMAND ${PATHFINDER_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/render_figures.sh"
        "${CMAKE_CURRENT_BINARY_DIR}/study_e2e/files/out/figures" "${CMAKE_CURRENT_BINARY_DIR}/rendered_figures")
    set_tests_properties("${rendered}" PROPERTIES FIXTURES_REQUIRED study_quick_figures
      LABELS "study;program" SKIP_RETURN_CODE 77 TIMEOUT 600 COST 30)
    add_test(NAME "study figures: the rendered check finds text off the canvas and a clipped marker"
      COMMAND ${PATHFINDER_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/render_figures.sh" --self-test
        "${CMAKE_CURRENT_BINARY_DIR}/rendered_self_test")
    set_tests_properties("study figures: the rendered check finds text off the canvas and a clipped marker"
      PROPERTIES LABELS "study" SKIP_RETURN_CODE 77)
    # report.tex compiled with pdflatex, its figures converted with rsvg-convert: no undefined
    # reference, no overfull box, every figure in the PDF; skipped, visibly, where pdflatex or
    # rsvg-convert is not installed.
    add_test(NAME "study report: report.tex of pathfinder_study --quick compiles with pdflatex"
      COMMAND ${PATHFINDER_BASH} "${CMAKE_CURRENT_SOURCE_DIR}/report_pdf.sh"
        "${CMAKE_CURRENT_BINARY_DIR}/study_e2e/files/out" "${CMAKE_CURRENT_BINARY_DIR}/report_pdf"
        $<TARGET_FILE:test_study> "${PROJECT_SOURCE_DIR}")
    set_tests_properties("study report: report.tex of pathfinder_study --quick compiles with pdflatex"
      PROPERTIES FIXTURES_REQUIRED study_quick_figures LABELS "study;program" SKIP_RETURN_CODE 77
      TIMEOUT 300)
  endif()
endif()

# The shipped study maps (the three paper-like maps and the map sets) are what the generator makes from their recorded seed, byte for byte:
# the generator and the random generator reproduce across machines and compilers.
if(TARGET pathfinder_make_maps)
  set(remade "${CMAKE_CURRENT_BINARY_DIR}/remade_maps")
  file(MAKE_DIRECTORY "${remade}")
  add_test(NAME "study maps: regenerate" COMMAND $<TARGET_FILE:pathfinder_make_maps> ${remade})
  set_tests_properties("study maps: regenerate" PROPERTIES FIXTURES_SETUP remade_maps LABELS "study;program")
  file(GLOB shipped_maps RELATIVE "${PROJECT_SOURCE_DIR}/data/maps" CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/data/maps/study_*.txt" "${PROJECT_SOURCE_DIR}/data/maps/random_*.txt"
    "${PROJECT_SOURCE_DIR}/data/maps/detour_*.txt")
  foreach(name IN LISTS shipped_maps)
    add_test(NAME "study maps: ${name} reproduces"
      COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/data/maps/${name} ${remade}/${name})
    set_tests_properties("study maps: ${name} reproduces" PROPERTIES FIXTURES_REQUIRED remade_maps
      LABELS "study;program")
  endforeach()
endif()
