#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI's per-header check: every public header compiles alone (-fsyntax-only, one unit a header,
# included twice for its guards). The test build checks one unit a module instead
# (tests/self_contained), and the engine-flags check is a ctest test (tests/packaging).
# Usage: scripts/check_headers.sh   ($JOBS units at a time, default 2; $CXX, default g++)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}
compiler=${CXX:-g++}
mapfile -t headers < <(cd include && find pathfinder -name '*.hpp' | sort)
echo "check_headers: ${#headers[@]} headers, each alone, with $compiler -fsyntax-only"
failures=$(printf '%s\n' "${headers[@]}" | xargs -P "$jobs" -I{} sh -c \
  'printf "#include <%s>\n#include <%s>\n" "$1" "$1" | '"$compiler"' -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Iinclude -isystem /usr/include/eigen3 -x c++ - >/dev/null 2>&1 || echo "$1"' _ {})
if [ -n "$failures" ]; then
  echo "check_headers: these do not compile alone:"; echo "$failures"
  for header in $failures; do
    printf '#include <%s>\n' "$header" | "$compiler" -std=c++17 -fsyntax-only -Iinclude -isystem /usr/include/eigen3 -x c++ - 2>&1 | head -20
  done
  exit 1
fi
echo "check_headers: all ${#headers[@]} compile alone"
