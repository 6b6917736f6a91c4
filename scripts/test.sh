#!/usr/bin/env bash
# Set up, build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The benchmarks are not run by ctest; they are left out of this build. Build them with
# `cmake -B build -DPCP_BUILD_BENCHMARKS=ON && cmake --build build`.
# Build time: fresh clones on a quiet machine (load 0.4-2): at ba13ded (one group for the four
# post-cross-map stages) 18 min 59 s wall, 30.1 min user + 2.5 sys, ctest 202 s; at e1dda12 (that
# group split in two) 18 min 38 s wall, 30.9 min user + 2.5 sys, ctest 183 s; 297 tests pass,
# 0 warnings. The last unit to compile (test_group_entry) still waits for the programs.
# Before: a clean CI run (build + tests, 2 cores) took 22 min on the CI (1321 s at da0308f)
# and 45 min wall, 46 min of CPU (42.7 user + 3.4 sys) in a fresh clone on the shared machine
# under load; about 36 min of that CPU is the build, 10 min the tests (620 s summed, 316 s wall
# with -j2). Each test binary is one unity translation unit (PCP_UNITY_BUILD, on by default), and
# the stage binaries of a group (test/CMakeLists.txt) are compiled as one binary
# (PCP_GROUPED_TESTS, on here), since most of a unit's CPU is the pipeline's shared inline code:
# measured CPU s (user + sys, under load 10-16): precompiled header 48; examples/polycube_map.cpp
# 152 at -O3 (141 at -O2, 45 front end only; clang++ 14 without precompiled header 133 and half
# the memory); test_map 114 + test_pair 152 + test_polycube_map 96 = 362 as three binaries, 264
# as test_group_maps.
# ctest starts the slow tests first (COST, cmake/pcp_test_costs.cmake). Measure a whole build with
# cmake/pcp_time_launcher.sh. Stage binaries only, or no unity builds:
# PCP_CMAKE_ARGS='-DPCP_BUILD_BENCHMARKS=OFF -DPCP_GROUPED_TESTS=OFF' bash scripts/test.sh
# PCP_CMAKE_ARGS='-DPCP_BUILD_BENCHMARKS=OFF -DPCP_UNITY_BUILD=OFF' bash scripts/test.sh
PCP_CMAKE_ARGS="${PCP_CMAKE_ARGS:--DPCP_BUILD_BENCHMARKS=OFF -DPCP_GROUPED_TESTS=ON}" bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${PCP_JOBS:-$(nproc)}"
