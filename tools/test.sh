#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs the whole test suite:
#   tools/test.sh [release|debug|asan|all]
# release (the default), debug or asan: that preset's build in build/<preset> and its ctest.
# all: release, then asan (AddressSanitizer + UndefinedBehaviorSanitizer;
# third-party leak suppressions in tools/sanitizers/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
choice="${1:-release}"
case "$choice" in
  release | debug | asan) presets=("$choice") ;;
  all) presets=(release asan) ;;
  *) echo "test.sh: unknown preset '$choice' (release, debug, asan or all)" >&2; exit 2 ;;
esac
bash tools/setup.sh test
for preset in "${presets[@]}"; do
  echo "test.sh: $preset"
  bash tools/build.sh "$preset"
  ctest --preset "$preset" -j 2
done
