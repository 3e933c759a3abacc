#!/bin/sh
# Runs one renderer test command (a gtest executable and its arguments: one test case, or the
# listing gtest_discover_tests asks for) under its own X server, Xvfb with Mesa's llvmpipe. Set
# as the test executables' CROSSCOMPILING_EMULATOR, so ctest starts every case through it.
# Each run gets its own X authority file (-f) in its own directory: ctest runs cases in
# parallel, and without -f xvfb-run makes a temporary directory whose failed cleanup makes it
# exit 5 whatever the test did. -a picks a free display (xvfb-run retries if another run took it).
dir=$(mktemp -d "${TMPDIR:-/tmp}/lahaut_xvfb.XXXXXX") || exit 1
xvfb-run -a -f "$dir/xauth" "$@"
rc=$?
rm -rf "$dir"
exit $rc
