#!/usr/bin/env bash
# Installs the Debian packages Lahaut needs. Idempotent; silent when everything is there.
#   tools/setup.sh        what building and running needs
#   tools/setup.sh test   that, plus the real clients the tests load our output in
#                         (Blender, node for the glTF validator and three.js, pytest, Dask) and
#                         assimp-testmodels (other projects' models, flown as houses in the tests)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libglm-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libglfw3-dev libassimp-dev libimgui-dev libepoxy-dev libstb-dev
  xvfb xauth xdotool ffmpeg mesa-utils libgl1-mesa-dri
  python3-matplotlib clang libclang-rt-14-dev
  libtinygltf-dev pybind11-dev python3-dev python3-numpy
)
if [ "${1:-}" = test ]; then
  packages+=(blender python3-pytest python3-distributed nodejs assimp-testmodels)
  # npm comes with some node builds (NodeSource's); Debian ships it apart.
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
