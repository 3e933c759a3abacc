#!/usr/bin/env bash
# Installs the Node clients the export tests load Lahaut's glTF files in (tools/node/package.json:
# the Khronos glTF-Validator and three.js, versions pinned by its package-lock.json) into DIR
# (a folder of the build: build/<preset>/node_clients), never globally. ctest runs it as the
# fixture of the tests that need them (tests/export/CMakeLists.txt); it does nothing when DIR
# already holds this lockfile's install. A failed install (offline) fails only under CI.
#   tools/node_clients.sh DIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dir="${1:?usage: tools/node_clients.sh DIR}"
mkdir -p "$dir"
if [[ -f "$dir/package-lock.json" && -d "$dir/node_modules/gltf-validator" && -d "$dir/node_modules/three" ]] &&
   cmp -s "$here/node/package-lock.json" "$dir/package-lock.json"; then
  exit 0
fi
cp "$here/node/package.json" "$here/node/package-lock.json" "$dir/"
cd "$dir"
if ! npm ci --no-audit --no-fund --loglevel=error; then
  # Offline on a developer's machine: the tests that need the clients then skip, saying why;
  # under CI (CI=true) they must run, so the install's failure is the fixture's.
  rm -rf node_modules
  echo "tools/node_clients.sh: npm ci failed: the node clients are not installed in $dir" >&2
  [[ -z "${CI:-}" ]] || exit 1
fi
