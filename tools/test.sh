#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the whole test suite: tools/test.sh [release|debug|asan]
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh "${1:-release}"
ctest --preset "${1:-release}" -j 2
