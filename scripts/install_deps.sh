#!/usr/bin/env bash
# Installs what tracelab needs from Debian 12's packages (as root). Quiet and
# quick when everything is already there, so every other script can call it.
set -euo pipefail

packages=(
  build-essential cmake pkg-config python3 clang-format
  libglm-dev libtinyobjloader-dev libstb-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  libglfw3-dev libgl-dev libosmesa6-dev libimgui-dev  # the viewer and its headless test
  xvfb xauth                                          # the viewer's smoke test in CI
  clang libclang-rt-14-dev                            # libFuzzer for scripts/fuzz.sh
  libopenexr-dev                                      # EXR images (the reference implementation)
  libtbb-dev libembree-dev                            # optional references: tbb scheduler, embree structure
  libopenmpi-dev openmpi-bin                          # optional: render and bench --sweep across MPI ranks
  libtinygltf-dev libassimp-dev                       # glTF and PLY scenes (tracer/scene)
)
packages+=("$@")  # extra packages a caller needs (e.g. python3-matplotlib)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install_deps: missing packages: ${missing[*]}; run as root (or: sudo $0)" >&2
  exit 1
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
