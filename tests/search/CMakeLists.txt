# SPDX-License-Identifier: MIT
# The MovingAI ground-truth test for every algorithm is tests/search_jps/movingai.cpp.
pathfinder_add_test(test_search SOURCES astar.cpp distance_field.cpp LABELS search)

# The example program, checked by its output and exit codes.
if(TARGET pathfinder_astar)
  set(astar $<TARGET_FILE:pathfinder_astar>)
  add_test(NAME "pathfinder_astar: demo map" COMMAND ${astar} --render)
  set_tests_properties("pathfinder_astar: demo map" PROPERTIES LABELS "search;program"
    PASS_REGULAR_EXPRESSION "length     37\\.000000 \\(37 steps\\)")
  add_test(NAME "pathfinder_astar: json" COMMAND ${astar} --json --map ${PROJECT_SOURCE_DIR}/data/maps/demo.txt
    --connectivity 8 --start 0,0 --goal 19,0)
  set_tests_properties("pathfinder_astar: json" PROPERTIES LABELS "search;program"
    PASS_REGULAR_EXPRESSION "\"found\": true, \"length\": [0-9.]+, \"steps\": [0-9]+")
  foreach(case IN ITEMS
      "bad_flag|--frobnicate|unknown flag"
      "bad_connectivity|--connectivity^6|--connectivity: must be 4 or 8"
      "bad_heuristic|--heuristic^magic|--heuristic: unknown heuristic"
      "bad_weight|--weight^nan|--weight: 'nan' is not finite"
      "missing_map|--map^/nonexistent.map|/nonexistent.map: no such file"
      "bad_map|--map^${CMAKE_CURRENT_SOURCE_DIR}/data/ragged.txt|ragged.txt:2:4: ragged row"
      "no_goal|--map^${CMAKE_CURRENT_SOURCE_DIR}/data/no_goal.txt|the map has no goal 'G' and no --goal was given"
      "blocked_start|--start^8,0|--start: \\(8, 0\\) is blocked"
      "count_overflow|--start^99999999999999999999999,0|--start: '99999999999999999999999' is too large"
      "signed_count|--start^ 1,0|--start: ' 1' is not a non-negative integer"
      "scen_blocked_goal|--map^${CMAKE_CURRENT_SOURCE_DIR}/data/blocked.map^--scen^${CMAKE_CURRENT_SOURCE_DIR}/data/blocked.scen|blocked.scen:3: start \\(1, 1\\) is blocked"
      # #13: a 54-byte .scen declaring 65536 x 4096 beside a 3 x 3 map allocated 4.46 GB.
      "scen_huge_size|--map^${CMAKE_CURRENT_SOURCE_DIR}/data/blocked.map^--scen^${CMAKE_CURRENT_SOURCE_DIR}/data/huge_size.scen|huge_size\\.scen:2:[0-9]+: scenario map size 65536 x 4096 exceeds the limit of 16777216 cells"
      "duplicate_flag|--json^--json|--json: given more than once")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    list(GET parts 2 expected)
    add_test(NAME "pathfinder_astar: ${name} exits 2"
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=${astar} "-DARGS=${args}" -DEXPECT_CODE=2 "-DEXPECT_STDERR=${expected}"
        -P ${PROJECT_SOURCE_DIR}/cmake/PathfinderRunExpect.cmake)
    set_tests_properties("pathfinder_astar: ${name} exits 2" PROPERTIES LABELS "search;program")
  endforeach()
  set(movingai_scen "${PATHFINDER_MOVINGAI_DIR}/dao/arena.map.scen")
  if(EXISTS "${movingai_scen}")
    add_test(NAME "pathfinder_astar: arena scenario matches" COMMAND ${astar} --json
      --map ${PATHFINDER_MOVINGAI_DIR}/dao/arena.map --scen ${movingai_scen})
    set_tests_properties("pathfinder_astar: arena scenario matches" PROPERTIES LABELS "search;program;movingai"
      PASS_REGULAR_EXPRESSION "\"problems\": 160, \"mismatches\": 0, \"unsolved\": 0")
  else()
    message(STATUS "pathfinder: MovingAI sample not found at ${PATHFINDER_MOVINGAI_DIR}: its program test is skipped")
  endif()
endif()
