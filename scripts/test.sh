#!/usr/bin/env bash
# Set up, build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The benchmarks are not run by ctest; leaving them out of this build keeps a clean CI run
# (build + tests on 2 cores) near 16 minutes instead of 20. Build them with
# `cmake -B build -DPCP_BUILD_BENCHMARKS=ON && cmake --build build`.
PCP_CMAKE_ARGS="${PCP_CMAKE_ARGS:--DPCP_BUILD_BENCHMARKS=OFF}" bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${PCP_JOBS:-$(nproc)}"
