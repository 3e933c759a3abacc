#!/usr/bin/env bash
# Sets up, builds and runs Lahaut: the sandbox where there is a display, otherwise a headless
# render of the default scene (it says where the picture went). Extra arguments go to `lahaut`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
exe=build/release/app/lahaut
if [ $# -gt 0 ]; then exec "$exe" "$@"; fi
if "$exe" --help | grep -q '^ *run '; then
  if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then exec "$exe" run; fi
  mkdir -p out
  echo "no display: rendering the default scene headless"
  xvfb-run -a "$exe" render --scene up --seconds 8 --out out/up.png
  echo "wrote out/up.png"
else
  exec "$exe" step --scene up --seconds 10
fi
