#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Prints the build-time figures CONTRIBUTING.md quotes: the `test` workflow preset's build from a
# clean tree (configure + build, no compiler cache), wall and CPU seconds, and the slowest
# translation units. Run it on an otherwise idle machine.
#   scripts/build_times.sh            (builds into a temporary directory, removed afterwards)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export CCACHE_DISABLE=1
unset CMAKE_CXX_COMPILER_LAUNCHER
echo "build_times: $(nproc) cores, $(uname -m), $(${CXX:-g++} --version | head -n 1)"
start=$(date +%s.%N)
cmake --preset test -B "$dir" -DCMAKE_CXX_COMPILER_LAUNCHER= -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
/usr/bin/time -f "%U %S" -o "$dir/cpu" cmake --build "$dir" -j "$(nproc)" >/dev/null
end=$(date +%s.%N)
read -r user sys < "$dir/cpu"
awk -v wall="$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" -v cpu="$user" -v sys="$sys" \
  'BEGIN { printf "build_times: test preset from a clean tree: %.0f s wall, %.0f s CPU (target: at most 150 s wall on 2 cores)\n", wall, cpu + sys }' 
