#!/usr/bin/env bash
# Set up, build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${PCP_JOBS:-$(nproc)}"
