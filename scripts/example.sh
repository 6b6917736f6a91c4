#!/usr/bin/env bash
# Set up, build, and run the main example on the project's own generated meshes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
OUT="${PCP_EXAMPLE_OUT:-$PWD/example_output}"
mkdir -p "$OUT"
"$BUILD_DIR/examples/make_polycube" "$BUILD_DIR/generated_meshes/animal_a.off" \
    --out "$OUT/animal_a.polycube" --obj "$OUT/animal_a_polycube.obj"
echo "Output written to $OUT"
