#!/usr/bin/env bash
# Set up, build, and run the main example on the project's own generated meshes: the automatic
# polycube of a generated animal, then its polycube map (polycube_morph replaces this when it exists).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${PCP_BUILD_DIR:-build}"
OUT="${PCP_EXAMPLE_OUT:-$PWD/example_output}"
mkdir -p "$OUT"
"$BUILD_DIR/examples/make_polycube" "$BUILD_DIR/generated_meshes/animal_a.off" \
    --out "$OUT/animal_a.polycube" --obj "$OUT/animal_a_polycube.obj"
# The current pipeline's furthest stage that works on the embedded default: the certified
# polycube map (automatic labeling -> polycube -> bijective map), with report.json.
"$BUILD_DIR/examples/polycube_map" "$BUILD_DIR/generated_meshes/animal_a.off" --out "$OUT/animal_a_map"
echo "Output written to $OUT (animal_a.polycube, animal_a_polycube.obj, animal_a_map/report.json, animal_a_map/mesh_on_polycube.off)"
