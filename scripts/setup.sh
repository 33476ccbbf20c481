#!/usr/bin/env bash
# Installs the Debian 12 packages rastertruth needs (only those missing) and builds it (Release) in build/.
# Sourced by demo.sh and test.sh; run as root on a fresh machine, or as a user who already has the packages.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${RASTERTRUTH_BUILD:-$ROOT/build}"

# Every dependency, as DESIGN.md lists it, plus the toolchain, idiff (a cross-check for the metrics) and chromium
# (headless, for the test that opens report.html; installed --no-install-recommends like the rest), GNU parallel
# (for the test of the README's sharded-sweep recipe), python3-jsonschema (for the test of docs/schema), pybind11
# with Debian's python3, numpy and pytest for the Python module, and EGL with Mesa (llvmpipe) for the gl renderer.
PACKAGES=(
  build-essential cmake git pkg-config
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev libglm-dev libtinygltf-dev libtinyobjloader-dev
  catch2 libtbb-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri
  chromium parallel python3-jsonschema
  pybind11-dev python3-dev python3-numpy python3-pytest
)

missing_packages() {
  local p
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}

install_missing() {
  local missing
  missing=$(missing_packages)
  [ -z "$missing" ] && return 0
  echo "rastertruth: installing Debian packages:" $missing
  if [ "$(id -u)" -ne 0 ]; then
    echo "rastertruth: these packages are missing and installing them needs root: $missing" >&2
    exit 1
  fi
  apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
}

build() {
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" -j2
}

install_missing
build
