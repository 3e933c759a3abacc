// Ctrl+C (SIGINT) or SIGTERM while `render` writes a PNG sequence or an .mp4: no hidden
// .partial file or frame folder is left behind, no target appears, ffmpeg does not outlive the
// run, and the process ends killed by that signal. The signal goes to the run's process group,
// as a terminal's Ctrl+C does (ffmpeg gets it too). Run under xvfb-run by ctest.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/argv_runner.hpp"

namespace fs = std::filesystem;
using lahaut::test::fresh_dir;
using lahaut::test::partial_written;
using lahaut::test::start_lahaut;
using lahaut::test::tree;
using lahaut::test::wait_lahaut;
using lahaut::test::wait_until;

namespace {

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

class RenderInterrupted : public ::testing::TestWithParam<int> {
 protected:
  void interrupt(const std::string& out, const fs::path& dir) {
    // Minutes of frames: it is still writing when the signal comes.
    const auto started = start_lahaut(
        {"render", "--scene", "balloon", "--width", "64", "--height", "64", "--seconds", "1000", "--fps", "10",
         "--out", out},
        dir);
    ASSERT_GT(started.pid, 0);
    const bool writing = wait_until([&] { return partial_written(dir); });
    ::kill(-started.pid, GetParam());
    const auto r = wait_lahaut(started);
    ASSERT_TRUE(writing) << "the run never started writing: " << r.err;
    EXPECT_FALSE(r.exited) << "exit " << r.exit_code << ": " << r.err;
    EXPECT_EQ(r.signal, GetParam()) << r.err;
    // Nothing of the run is left in its group (ffmpeg was killed and reaped by the handler).
    EXPECT_NE(::kill(-started.pid, 0), 0) << "a process of the run outlived it";
    EXPECT_TRUE(tree(dir).empty()) << *tree(dir).begin();
  }
};

TEST_P(RenderInterrupted, APngSequenceLeavesNothing) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run -a)";
  const fs::path dir = fresh_dir("render_interrupt_seq_" + std::to_string(GetParam()));
  interrupt("frames/", dir);
  fs::remove_all(dir);
}

TEST_P(RenderInterrupted, AnMp4LeavesNothing) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run -a)";
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg on PATH";
  const fs::path dir = fresh_dir("render_interrupt_mp4_" + std::to_string(GetParam()));
  interrupt("clip.mp4", dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, RenderInterrupted, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(i.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

}  // namespace
