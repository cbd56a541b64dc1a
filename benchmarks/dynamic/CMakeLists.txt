# SPDX-License-Identifier: MIT
# bench_dynamic: the hybrid agent of #25 (global A* plan + local policy) in a world of moving
# obstacles on a 512 x 512 map, its decision time per step against A* replanning every step, on
# the same episodes.
pathfinder_add_benchmark(bench_dynamic SOURCES bench_dynamic.cpp LIBRARIES pathfinder_dev_flags)

# Smoke run with the tests on (the `test` preset, so CI): two short episodes, a short training.
# Without the MovingAI sample it runs on a generated 512 x 512 map, so it always runs.
if(PATHFINDER_BUILD_TESTS)
  add_test(NAME "benchmark smoke: bench_dynamic" COMMAND bench_dynamic --episodes 2 --obstacles 40
    --train-episodes 100 --min-steps 100 --max-steps 600)
  set_tests_properties("benchmark smoke: bench_dynamic" PROPERTIES LABELS "benchmark" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "replanning A\\* p99 / hybrid")
endif()
