#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing), then configures and builds
# it in ./build (or $PCP_BUILD_DIR). Used by scripts/example.sh and scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libgtest-dev libbenchmark-dev doxygen libtinygltf-dev libstb-dev nlohmann-json3-dev
          libcli11-dev ninja-build)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "[setup] installing: ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

BUILD_DIR="${PCP_BUILD_DIR:-build}"
JOBS="${PCP_JOBS:-$(nproc)}"
# Ninja for a new build directory ($PCP_GENERATOR overrides it): it keeps both cores busy across
# targets better than make. An existing build directory keeps the generator it was made with.
GENERATOR_ARGS=()
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  GEN="${PCP_GENERATOR:-Ninja}"
  if [ "$GEN" != "Ninja" ] || command -v ninja >/dev/null; then GENERATOR_ARGS=(-G "$GEN"); fi
fi
cmake -S . -B "$BUILD_DIR" "${GENERATOR_ARGS[@]}" -DCMAKE_BUILD_TYPE=Release ${PCP_CMAKE_ARGS:-} >&2
cmake --build "$BUILD_DIR" -j "$JOBS" >&2
