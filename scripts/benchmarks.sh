#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the benchmarks in Release and prints every measured target in one go:
#   - search: A*, Dijkstra, JPS, JPS+ and Boost.Graph on the MovingAI sample (bench_search);
#   - unknown terrain: D* Lite, repeated A* and repeated JPS navigating the MovingAI sample
#     under a sensor (bench_unknown_terrain);
#   - dynamic worlds: the hybrid agent's decision time among moving obstacles on a 512 x 512 map
#     against A* replanning every step, with the map known and under a sensor (bench_dynamic);
#   - learning: Q-learning training steps per second next to a plain reference loop (bench_rl);
#   - the DQN: gradient updates, the roofline (the update's GFLOP/s against Eigen's GEMM on the
#     same shapes) and environment steps per second next to PyTorch on OpenBLAS (bench_dqn);
#   - the study: the full default study's wall time (pathfinder_study, 2 threads = this machine).
#   - Python: binding overhead, threads, networkx/scipy and VectorEnv vs numpy (bench_python.py).
# Run it on an otherwise idle machine; figures from a loaded one are not comparable.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# The DQN benchmark's peer: PyTorch from Debian (python3-torch), for the benchmarks only, on a
# real BLAS: Debian's python3-torch calls the libblas.so.3 alternative, the reference BLAS unless
# an optimised one is installed, so the peer gets libopenblas0-serial (one thread, as ours).
dqn_peer_packages=()
for package in python3-torch libopenblas0-serial; do
  if command -v dpkg-query >/dev/null 2>&1 && ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    dqn_peer_packages+=("$package")
  fi
done
if [ "${#dqn_peer_packages[@]}" -gt 0 ]; then
  echo "benchmarks: installing ${dqn_peer_packages[*]} (the PyTorch peer of bench_dqn and its BLAS)"
  if [ "$(id -u)" -eq 0 ]; then apt-get install -y -qq --no-install-recommends "${dqn_peer_packages[@]}"; else sudo apt-get install -y -qq --no-install-recommends "${dqn_peer_packages[@]}"; fi
fi
cmake --preset release >/dev/null
cmake --build --preset release --target bench_search bench_rl bench_dqn pathfinder_study
build=build/release
export PATHFINDER_MOVINGAI_DIR="${PATHFINDER_MOVINGAI_DIR:-$(cd .. && pwd)/shared/data/movingai}"
echo "== bench_search (MovingAI sample at $PATHFINDER_MOVINGAI_DIR)"
"$build/benchmarks/search/bench_search" --rounds "${ROUNDS:-3}" --min-seconds 1 --markdown "$build/bench_search.md"
echo
echo "== bench_unknown_terrain (unknown terrain: D* Lite against repeated A* and repeated JPS, #25)"
cmake --build --preset release --target bench_unknown_terrain
"$build/benchmarks/search/bench_unknown_terrain" --markdown "$build/bench_unknown_terrain.md"
echo
echo "== bench_dynamic (the hybrid agent among moving obstacles against A* replanning every step, #25)"
cmake --build --preset release --target bench_dynamic
"$build/benchmarks/dynamic/bench_dynamic" --seed 31
"$build/benchmarks/dynamic/bench_dynamic" --seed 31 --sensor 3
echo
echo "== bench_rl"
"$build/benchmarks/rl/bench_rl" --benchmark_min_time=0.5
echo
echo "== bench_dqn (the DQN's updates, the roofline, environment steps; PyTorch on OpenBLAS, one thread, as the peer)"
# The peer's BLAS is chosen by the loader's path; bench_dqn prints what the peer mapped.
LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-serial \
  "$build/benchmarks/dqn/bench_dqn" --seconds "${DQN_SECONDS:-5}" --rounds "${DQN_ROUNDS:-3}"
echo
echo "== bench_dqn, the peer on the reference BLAS (for the record: a crippled peer, not the ratio)"
LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas \
  "$build/benchmarks/dqn/bench_dqn" --seconds "${DQN_SECONDS:-5}" --rounds "${DQN_ROUNDS:-3}" | grep -E "^(round|PyTorch peer|DQN updates per CPU)"
# The libtorch C++ peer (no Python overhead), where Debian's libtorch-dev is installed: the same
# update in C++ on the same BLAS; rounds alternate with ours, per CPU second.
if [ -d /usr/include/torch/csrc/api/include ]; then
  echo
  echo "== bench_dqn against the libtorch C++ peer (benchmarks/dqn/torch_cpp_peer.cpp, OpenBLAS)"
  g++ -O2 -std=c++17 -DNDEBUG benchmarks/dqn/torch_cpp_peer.cpp -I/usr/include/torch/csrc/api/include \
    -o "$build/torch_cpp_peer" -ltorch -ltorch_cpu -lc10
  ratios=()
  for round in $(seq "${DQN_ROUNDS:-3}"); do
    ours=$(LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-serial "$build/benchmarks/dqn/bench_dqn" \
      --seconds "${DQN_SECONDS:-5}" --no-peer | awk '/^DQN updates/ {print $NF}')
    theirs=$(LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-serial "$build/torch_cpp_peer" "${DQN_SECONDS:-5}" \
      | sed 's/.*"dqn_updates_per_cpu_second": \([0-9.]*\).*/\1/')
    ratio=$(awk -v a="$ours" -v b="$theirs" 'BEGIN {printf "%.2f", a / b}')
    ratios+=("$ratio")
    echo "round $round: pathfinder $ours DQN updates per CPU s, libtorch C++ $theirs (${ratio}x)"
  done
  printf '%s\n' "${ratios[@]}" | sort -n | awk '{v[NR] = $1} END {m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "ratio to libtorch C++: min %.2fx, median %.2fx, max %.2fx\n", v[1], m, v[NR]}'
else
  echo "(libtorch C++ peer skipped: Debian's libtorch-dev is not installed)"
fi
echo
echo "== full default study"
out=$(mktemp -d)
"$build/examples/study/pathfinder_study" --threads 2 --out "$out" | tail -n 1
rm -rf "$out"
echo
echo "== Python module (benchmarks/python/bench_python.py, for Debian's /usr/bin/python3)"
# A Release build of the module only, in its own tree; networkx and scipy are its peers.
cmake -S . -B build/python-release -DCMAKE_BUILD_TYPE=Release -DPATHFINDER_BUILD_PYTHON=ON \
  -DPATHFINDER_BUILD_TESTS=OFF -DPATHFINDER_BUILD_EXAMPLES=OFF -DPATHFINDER_BUILD_BENCHMARKS=OFF \
  -DPATHFINDER_INSTALL=OFF -DPATHFINDER_PYTHON_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build build/python-release --target pathfinder_python -j 2
PYTHONPATH=build/python-release/python /usr/bin/python3 benchmarks/python/bench_python.py --rounds "${ROUNDS:-3}"
