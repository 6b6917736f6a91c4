#!/usr/bin/env bash
# Set up, build, and run the main example on the project's own generated meshes:
# polycube_morph with no arguments cross-parameterizes the generated animal pair
# (animal_a.off -> animal_b.off), builds the compatible semi-regular pair and writes the morph
# (frames, morph.glb, report.json).
# Exit status of polycube_morph: 0 certified, 2 bad input, 3 the method cannot succeed (also a
# cross map that is computed but not certified: its files are then written for inspection only).
# Today (issue 6 open) the animal pair ends with 3: both polycube maps are certified but the map
# between the polycubes folds on a few charts. This script then says so and still exits 0, since
# every stage ran and reported honestly; any other failure (bad input, crash) fails the script.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit $?
BUILD_DIR="${PCP_BUILD_DIR:-build}"
OUT="${PCP_EXAMPLE_OUT:-$PWD/example_output}"
mkdir -p "$OUT"
"$BUILD_DIR/examples/polycube_morph" --out "$OUT/animal_morph"
status=$?
echo "Output written to $OUT/animal_morph (source_on_target.off, remesh_source.off, remesh_target.off, frame_*.off, morph.glb, report.json); polycube_morph exit status $status"
case $status in
  0) exit 0 ;;
  3) echo "polycube_morph: the cross map of the animal pair is not certified bijective (see report.json 'status'); the files are for inspection"
     exit 0 ;;
  *) exit $status ;;
esac
