#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The per-header checks CI runs (the test build has one check a module instead, for speed):
#   1. every public header compiles alone (-fsyntax-only, one unit a header, included twice);
#   2. the standard-library-only headers (config, core, grid, search, schedule) and their single
#      header compile without a warning under an engine's flags, with g++ and clang++:
#      -Wall -Wextra -Wpedantic -Wshadow -Wconversion -fno-exceptions -fno-rtti -Werror.
# Usage: scripts/check_headers.sh   (runs two compilers' checks two at a time)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}
engine_flags=(-std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wshadow -Wconversion -fno-exceptions -fno-rtti -Werror)

check() { # compiler flags... -- header
    local header="${*: -1}"
    local flags=("${@:1:$#-1}")
    if ! printf '#include <%s>\n#include <%s>\n' "$header" "$header" | "${flags[@]}" -x c++ - 2>/tmp/check_headers.$$.err; then
        echo "FAIL: ${flags[0]} $header"; cat /tmp/check_headers.$$.err; rm -f /tmp/check_headers.$$.err; return 1
    fi
    rm -f /tmp/check_headers.$$.err
}
export -f check

status=0
mapfile -t headers < <(cd include && find pathfinder -name '*.hpp' | sort)
mapfile -t std_only < <(printf '%s\n' "${headers[@]}" | grep -E '^pathfinder/((config|core|grid|search|schedule)/|(core|grid|search|schedule)\.hpp$)')
echo "check_headers: ${#headers[@]} headers alone (g++), ${#std_only[@]} standard-library-only headers under engine flags (g++, clang++)"
printf '%s\n' "${headers[@]}" | xargs -P "$jobs" -I{} bash -c 'check g++ -std=c++17 -fsyntax-only -Iinclude -isystem /usr/include/eigen3 {}' || status=1
for compiler in g++ clang++; do
    if ! command -v "$compiler" >/dev/null; then echo "check_headers: SKIPPED $compiler (not installed)"; continue; fi
    printf '%s\n' "${std_only[@]}" | xargs -P "$jobs" -I{} bash -c "check $compiler ${engine_flags[*]} -Iinclude {}" || status=1
    check "$compiler" "${engine_flags[@]}" -Isingle_include pathfinder/pathfinder_search.hpp || status=1
done
[ "$status" -eq 0 ] && echo "check_headers: all passed"
exit "$status"
