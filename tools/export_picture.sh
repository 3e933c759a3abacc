#!/usr/bin/env bash
# The picture in docs/export.md: `up` exported and rendered by Blender (Eevee, headless under
# xvfb-run) beside Lahaut's own frame at the same time.
#   tools/export_picture.sh [BUILD_DIR] [SECONDS] [OUT.png]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/release}"
t="${2:-6}"
out="${3:-$root/docs/images/export_up_blender.png}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/app/lahaut" export --scene up --seconds "$t" --fps 30 --out "$work/up.glb"
xvfb-run -a -f "$work/x.xauth" "$build/app/lahaut" render --scene up --seconds "$t" --width 640 --height 360 \
  --out "$work/lahaut.png"
xvfb-run -a -f "$work/x2.xauth" blender -b --factory-startup --python "$root/tools/export_picture.py" -- \
  "$work/up.glb" 30 "$t" 640 360 "$work/lahaut.png" "$work/both.png" >"$work/blender.log" 2>&1 ||
  { tail -20 "$work/blender.log"; exit 1; }
cp "$work/both.png" "$out"
echo "wrote $out"
