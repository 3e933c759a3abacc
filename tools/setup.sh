#!/usr/bin/env bash
# Installs the Debian packages Lahaut needs. Idempotent; silent when everything is there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libglm-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libglfw3-dev libassimp-dev libimgui-dev libepoxy-dev libstb-dev
  xvfb xauth xdotool ffmpeg mesa-utils libgl1-mesa-dri
  python3-matplotlib clang libclang-rt-14-dev
)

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
