#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer program of the text readers, fuzz_all, which holds every target (build
# preset `fuzz` in the `sanitize` tree, build/sanitize: clang++, libFuzzer, ASan and UBSan;
# Debian packages clang and libfuzzer-14-dev; after the sanitize workflow only fuzz_all's entry
# and the study-file reader are left to compile), and runs each target ($PATHFINDER_FUZZ_TARGET)
# for SECONDS seconds (default 60, or $FUZZ_SECONDS) from its seed corpus in
# tests/fuzz/corpus/<target>/. New inputs go to build/fuzz/corpus/<target>/ (the source tree is
# never written), crashes to build/fuzz/artifacts/; $FUZZ_JOBS sets the build jobs. The random seed is fixed ($FUZZ_SEED,
# default 1), so a CI run explores the same inputs as a local run of the same length. Prints the executions of each target;
# exits 1 when any target fails.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 20 ascii_map q_table
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-${FUZZ_SECONDS:-60}}"
[[ $# -gt 0 ]] && shift
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [[ "$seconds" -lt 1 ]]; then
  echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2
  exit 2
fi

# Configures the sanitize tree only when it is not there yet (after CI's sanitize workflow it is,
# and reconfiguring with other settings would rebuild it).
if [[ ! -f build/sanitize/CMakeCache.txt ]]; then
  configure=(--preset sanitize)
  if command -v ccache >/dev/null 2>&1; then configure+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake "${configure[@]}" >/dev/null
fi
cmake --build --preset fuzz ${FUZZ_JOBS:+-j "$FUZZ_JOBS"}

build=build/fuzz
bin_dir=build/sanitize/tests/fuzz
if [[ $# -gt 0 ]]; then
  targets=("$@")
else
  # Every target of tests/fuzz/CMakeLists.txt (the build lists them in fuzz_targets.txt, so a
  # target added there is picked up without editing this script).
  mapfile -t targets < "$bin_dir/fuzz_targets.txt"
fi
[[ ${#targets[@]} -gt 0 ]] || { echo "fuzz.sh: no fuzz targets in $bin_dir" >&2; exit 1; }

mkdir -p "$build/artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# One target per core at a time ($FUZZ_PARALLEL, default 2): each runs its full SECONDS.
parallel="${FUZZ_PARALLEL:-2}"
run_one() { # target -> writes $build/fuzz_<target>.result
  local target=$1
  local program="$bin_dir/fuzz_all" seeds="tests/fuzz/corpus/$target" work="$build/corpus/$target"
  local log="$build/fuzz_$target.log" result=ok
  if [[ ! -x "$program" ]]; then echo "fuzz.sh: no program $program" >&2; echo "$target FAILED ?" > "$build/fuzz_$target.result"; return; fi
  if [[ ! -d "$seeds" ]]; then echo "fuzz.sh: no seed corpus $seeds" >&2; echo "$target FAILED ?" > "$build/fuzz_$target.result"; return; fi
  mkdir -p "$work"
  echo "== fuzz_all $target for ${seconds}s (log: $log)"
  if ! PATHFINDER_FUZZ_TARGET="$target" "$program" -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" "$work" "$seeds" >"$log" 2>&1; then
    result=FAILED
    tail -n 40 "$log" >&2
  fi
  local execs
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  echo "$target $result ${execs:-?}" > "$build/fuzz_$target.result"
}
running=0
for target in "${targets[@]}"; do
  run_one "$target" &
  running=$((running + 1))
  if [[ "$running" -ge "$parallel" ]]; then wait -n || true; running=$((running - 1)); fi
done
wait
status=0
echo
for target in "${targets[@]}"; do
  read -r name result execs < "$build/fuzz_$target.result"
  printf '%-14s %-7s %12s executions in %ss\n' "$name" "$result" "$execs" "$seconds"
  [[ "$result" == ok ]] || status=1
done
exit "$status"
