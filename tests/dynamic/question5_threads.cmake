# SPDX-License-Identifier: MIT
# `pathfinder_dynamic study --quick --no-timing` on 1 and on 2 threads must write the same
# files, byte for byte (same seed, same numbers, whatever the thread count).
# -DPROGRAM=... -DWORK=<scratch directory> [-DMOVINGAI=<directory>]
file(REMOVE_RECURSE "${WORK}")
set(extra)
if(MOVINGAI AND IS_DIRECTORY "${MOVINGAI}")
  set(extra --movingai "${MOVINGAI}")
endif()
foreach(threads IN ITEMS 1 2)
  execute_process(COMMAND "${PROGRAM}" study --quick --no-timing --threads ${threads} --seed 11
      --out "${WORK}/threads${threads}" ${extra}
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "--threads ${threads} exited ${code}: ${err}")
  endif()
endforeach()
foreach(name IN ITEMS report.md dynamic.csv success.svg collisions.svg manifest.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
      "${WORK}/threads1/${name}" "${WORK}/threads2/${name}" RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "${name} differs between --threads 1 and --threads 2")
  endif()
endforeach()
file(READ "${WORK}/threads1/report.md" report)
if(NOT report MATCHES "# Question 5 of the study" OR NOT report MATCHES "## Verdict")
  message(FATAL_ERROR "report.md has no question 5 title or no verdict")
endif()
message(STATUS "the same five files on 1 and 2 threads")
