#!/usr/bin/env bash
# Set up, build, and run the main example on the project's own generated meshes:
# polycube_morph with no mesh argument cross-parameterizes the generated animal pair
# (animal_a.off -> animal_b.off), builds the compatible semi-regular pair, writes the morph
# (frames, morph.glb, report.json) and, with --texture, carries a procedural checkerboard of the
# source through the polycube onto the target (target.obj/.mtl, polycube_texture.png) and onto
# the textured morph.glb.
# Exit status of polycube_morph: 0 certified, 2 bad input, 3 the method cannot succeed (also a
# cross map that is computed but not certified: its files are then written for inspection only).
# Since commit 4b86b14 (Phi one-to-one on every chart) the animal pair is certified: exit 0 and
# "CERTIFIED" (measured 16:30 UTC). An uncertified result (exit 3) is said as such and the script
# still exits 0, since every stage ran and reported honestly; any other failure (bad input, crash)
# fails the script.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit $?
BUILD_DIR="${PCP_BUILD_DIR:-build}"
OUT="${PCP_EXAMPLE_OUT:-$PWD/example_output}"
mkdir -p "$OUT"
"$BUILD_DIR/examples/polycube_morph" --out "$OUT/animal_morph" --texture
status=$?
echo "Output written to $OUT/animal_morph (source_on_target.off, remesh_source.off, remesh_target.off, frame_*.off, morph.glb, target.obj, source.obj, polycube_texture.png, report.json); polycube_morph exit status $status"
case $status in
  0) echo "polycube_morph: CERTIFIED: the cross map of the animal pair is certified bijective"
     exit 0 ;;
  3) echo "polycube_morph: NOT CERTIFIED: the cross map of the animal pair is not certified bijective (see report.json 'status'); the files are for inspection"
     exit 0 ;;
  *) exit $status ;;
esac
