#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian/Ubuntu packages pathfinder builds with, when they are missing:
# a C++17 compiler, CMake, Eigen, Boost (Math, Graph), fmt, Catch2, Google Benchmark, and for the
# programs CLI11, toml++ and nlohmann/json; for the Python module (on in the test preset) pybind11,
# Python's headers, numpy and pytest, and scipy and networkx that its tests and benchmark compare with.
# Does nothing when everything is there; uses sudo when not run as root.
set -euo pipefail

packages=(g++ make cmake libeigen3-dev libboost-dev libfmt-dev catch2 libbenchmark-dev libcli11-dev
  libtomlplusplus-dev nlohmann-json3-dev
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-scipy python3-networkx)
# `install-deps.sh ci` adds what CI's extra stages use: clang-format (the format test), clang (the engine-flags and per-header
# checks, the sanitize preset), its sanitizer runtimes (only recommended by clang, and this
# script installs no recommendations) and libFuzzer (the fuzz stage); and matplotlib and PyTorch,
# which the Python examples' tests need (python/tests/test_examples.py; skipped without them).
if [ "${1:-}" = ci ]; then
  packages+=(clang clang-format libclang-rt-14-dev libfuzzer-14-dev librsvg2-bin python3-matplotlib python3-torch)
fi

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "install-deps: not a Debian-based system; install these yourself: ${packages[*]}" >&2
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
