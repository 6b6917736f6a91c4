#!/usr/bin/env bash
# Set up, build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The benchmarks are not run by ctest; they are left out of this build. Build them with
# `cmake -B build -DPCP_BUILD_BENCHMARKS=ON && cmake --build build`.
# Build time: a clean CI run (build + tests, 2 cores, idle) took 19.8-21 min with one translation
# unit per test file. Each test binary is now one unity translation unit (PCP_UNITY_BUILD, on by
# default), which compiles the shared pipeline templates once per binary: measured (CPU s, under
# load 8) test_pair's two files 283 -> 152; test_texture's three files 194 as one unit, about what
# test_texture_transfer.cpp alone took before (185). Measure a whole build with
# cmake/pcp_time_launcher.sh. Unity builds off:
# PCP_CMAKE_ARGS='-DPCP_BUILD_BENCHMARKS=OFF -DPCP_UNITY_BUILD=OFF' bash scripts/test.sh
PCP_CMAKE_ARGS="${PCP_CMAKE_ARGS:--DPCP_BUILD_BENCHMARKS=OFF}" bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${PCP_JOBS:-$(nproc)}"
