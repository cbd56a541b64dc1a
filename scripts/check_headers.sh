#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI's per-header checks, one unit a header, -fsyntax-only, with clang++ (the test build is g++'s,
# so each compiler sees every header; both use libstdc++, so what a header forgets to include
# fails under either):
#   1. every standard-library-only header (config, core, grid, search, schedule) compiles alone,
#      included twice for its guard, without a warning under an engine's flags (-Wconversion
#      -fno-exceptions -fno-rtti ...) (tests/packaging/engine_flags.cmake -DPER_HEADER=ON; ctest
#      checks the same headers together, with g++ and clang++);
#   2. every other public header (include/pathfinder) and every header of the study application
#      (examples/study/src) compiles alone, included twice, with -Wall -Wextra -Wpedantic.
# The test build checks one unit a module instead (tests/self_contained).
# Usage: scripts/check_headers.sh   ($JOBS units at a time, default 2; $CXX, default clang++)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}
compiler=${CXX:-clang++}

# Compiles each header named on stdin alone with the given include directories; prints failures.
check_alone() {
  xargs -P "$jobs" -I{} sh -c \
    'printf "#include \"%s\"\n#include \"%s\"\n" "$1" "$1" | '"$compiler"' -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic '"$*"' -isystem /usr/include/eigen3 -x c++ - >/dev/null 2>&1 || echo "$1"' _ {}
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The standard-library-only headers are checked by the engine-flags pass below (its list).
cmake -DCOMPILER=none -DSOURCE_DIR="$PWD" -DLIST_HEADERS="$work/std_only.txt" -P tests/packaging/engine_flags.cmake
# A header of #include lines alone (an umbrella such as pathfinder.hpp) is self-contained when
# each header it includes is, so it is not compiled again (tests/self_contained includes every
# umbrella in the test build). Comment and blank lines do not count as content.
has_content() { [ -n "$(sed -e 's://.*$::' "$1" | grep -v -e '^[[:space:]]*#' -e '^[[:space:]]*$')" ]; }
with_content() { while read -r header; do if has_content "$header"; then echo "$header"; fi; done; }
mapfile -t public < <(find include/pathfinder -name '*.hpp' | grep -vxF -f "$work/std_only.txt" | with_content | sort)
mapfile -t study < <(find examples/study/src -name '*.hpp' | with_content | sort)
# The standard-library-only headers under the engine flags, one at a time, beside the rest.
cmake -DCOMPILER="$compiler" -DSOURCE_DIR="$PWD" -DPER_HEADER=ON -DWORK_DIR="$work" -P tests/packaging/engine_flags.cmake &
engine_pass=$!
echo "check_headers: ${#public[@]} public headers with third-party dependencies and ${#study[@]} study-application headers (umbrellas of includes alone skipped), each alone, with $compiler -fsyntax-only"
failures=$( { printf '%s\n' "${public[@]}" | check_alone -I. -Iinclude;
              printf '%s\n' "${study[@]}" | check_alone -I. -Iinclude -Iexamples/study/src; } )
if [ -n "$failures" ]; then
  echo "check_headers: these do not compile alone:"; echo "$failures"
  for header in $failures; do
    printf '#include "%s"\n' "$header" | "$compiler" -std=c++17 -fsyntax-only -I. -Iinclude -Iexamples/study/src \
      -isystem /usr/include/eigen3 -x c++ - 2>&1 | head -20 || true
  done
  wait "$engine_pass" || true
  exit 1
fi
echo "check_headers: all $(( ${#public[@]} + ${#study[@]} )) compile alone"
wait "$engine_pass"

