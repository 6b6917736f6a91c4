#!/usr/bin/env bash
# Set up, build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The benchmarks are not run by ctest; they are left out of this build. Build them with
# `cmake -B build -DPCP_BUILD_BENCHMARKS=ON && cmake --build build`. Every example program is built
# (the CI must catch a program that no longer compiles), also the five that no test runs.
# Build time. Fresh clones on a quiet machine with make: at ba13ded 18 min 59 s wall, 30.1 min user
# + 2.5 sys, ctest 202 s; at e1dda12 18 min 38 s wall, 30.9 + 2.5 min, ctest 183 s (sum of the
# test times 358 s); 297 tests pass, 0 warnings. So the build is ~27 min of CPU: on 2 cores at
# least ~14 min even with both cores busy to the end. Since then (seventh session): Ninja
# (scripts/setup.sh), no target-level dependency of the test binaries on the programs (ctest
# fixtures build them), the grouped test binaries defined first so that they start first. The five
# examples no test runs cost make_polycube 43 s, mesh_distortion 26 s CPU (-O3, measured with
# cmake/pcp_time_launcher.sh under load 8-13), polycube_map ~150 s, polycube_surface and
# polycube_texture not measured. Other units measured (CPU s): precompiled header 45 + 4,
# generate_meshes 122 (3.6 GB), check_mesh 57, test_group_tools 339 (4.6 GB). CMake's Release -O3
# is kept: -O2 compiled test_group_tools in 337 s (0.4 % less). Fresh clones with Ninja on a quiet
# machine: e608bf6 18 min 29 s wall (33.3 min user + 2.5 sys, ctest 227 s: the camel/horse pairing
# test alone 200 s), d9ae792 18 min 26 s (33.0 + 2.6, ctest 166 s); 310 tests pass, 0 warnings.
# The build itself is now the critical path (~15.5 min).
# Before: a clean CI run took 22 min on the CI (1321 s at da0308f), 1240 s in the sixth session.
# Each test binary is one unity translation unit (PCP_UNITY_BUILD, on by default), and the stage
# binaries of a group (test/CMakeLists.txt) are compiled as one binary (PCP_GROUPED_TESTS, on
# here), since most of a unit's CPU is the pipeline's shared inline code: test_map 114 + test_pair
# 152 + test_polycube_map 96 = 362 s as three binaries, 264 s as test_group_maps.
# ctest starts the slow tests first (COST, cmake/pcp_test_costs.cmake). Measure a whole build with
# cmake/pcp_time_launcher.sh. Stage binaries only, or no unity builds:
# PCP_CMAKE_ARGS='-DPCP_BUILD_BENCHMARKS=OFF -DPCP_GROUPED_TESTS=OFF' bash scripts/test.sh
# PCP_CMAKE_ARGS='-DPCP_BUILD_BENCHMARKS=OFF -DPCP_UNITY_BUILD=OFF' bash scripts/test.sh
PCP_CMAKE_ARGS="${PCP_CMAKE_ARGS:--DPCP_BUILD_BENCHMARKS=OFF -DPCP_GROUPED_TESTS=ON}" bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${PCP_JOBS:-$(nproc)}"
