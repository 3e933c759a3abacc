// The one way a test gives up for want of its environment (no display, no xvfb-run, ffmpeg,
// xdotool, ...): a skip on a developer's machine, where a missing tool is a choice, but a
// failure when the environment variable CI is set (CI runs with CI=true), where a skip would let
// a whole part of the suite report "passed" without running.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>

namespace lahaut::test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0';
}

}  // namespace lahaut::test

// Returns from the calling test (or SetUp) with a skip, or with a failure under CI; `why` is
// streamed, as in LAHAUT_SKIP_OR_FAIL_IN_CI("needs ffmpeg on PATH").
#define LAHAUT_SKIP_OR_FAIL_IN_CI(why)                                                          \
  do {                                                                                          \
    if (::lahaut::test::in_ci()) {                                                              \
      GTEST_FAIL() << why << " (CI is set: a missing display or tool is a failure, not a skip)"; \
    } else {                                                                                    \
      GTEST_SKIP() << why;                                                                      \
    }                                                                                           \
  } while (0)
