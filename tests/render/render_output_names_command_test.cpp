// No user string reaches a shell: `render --out` takes names made of shell syntax (quotes, `;`,
// `$(...)`, backticks, pipes) as plain names for a PNG, a PNG sequence and an .mp4 (ffmpeg is
// started from an argument vector). Each run happens in a fresh directory, which afterwards holds
// the output under exactly that name and nothing else (a command a shell ran would have left its
// PWNED file there). Run under xvfb-run by ctest.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "app/argv_runner.hpp"

namespace fs = std::filesystem;
using lahaut::test::file_text;
using lahaut::test::fresh_dir;
using lahaut::test::hostile_names;
using lahaut::test::run_lahaut_argv;
using lahaut::test::tree;

namespace {

const std::vector<std::string> kRender = {"render", "--scene", "balloon", "--width", "64", "--height", "64"};

std::vector<std::string> render_args(std::vector<std::string> more) {
  std::vector<std::string> a = kRender;
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

bool have_ffmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

const std::string kPngMagic = "\x89PNG\r\n\x1a\n";

TEST(RenderOutputNames, APngTakesTheNameAsItIs) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run -a)";
  for (const std::string& stem : hostile_names()) {
    const std::string name = stem + ".png";
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_png");
    const auto r = run_lahaut_argv(render_args({"--seconds", "0", "--out", name}), dir);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    EXPECT_EQ(tree(dir), std::set<std::string>{name});
    EXPECT_EQ(file_text(dir / name).substr(0, 8), kPngMagic);
    fs::remove_all(dir);
  }
}

TEST(RenderOutputNames, APngSequenceTakesTheNameAsItIs) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run -a)";
  for (const std::string& name : hostile_names()) {
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_seq");
    // 0.3 s at 10 frames a second: three frames.
    const auto r = run_lahaut_argv(render_args({"--seconds", "0.3", "--fps", "10", "--out", name + "/"}), dir);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    EXPECT_EQ(tree(dir), (std::set<std::string>{name, name + "/frame_00000.png", name + "/frame_00001.png",
                                                name + "/frame_00002.png"}));
    EXPECT_EQ(file_text(dir / name / "frame_00002.png").substr(0, 8), kPngMagic);
    fs::remove_all(dir);
  }
}

// The real encoder, where it is installed (Debian's ffmpeg; tools/setup.sh installs it).
TEST(RenderOutputNames, AnMp4TakesTheNameAsItIs) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run -a)";
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg on PATH";
  for (const std::string& stem : hostile_names()) {
    const std::string name = stem + ".mp4";
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_mp4");
    const auto r = run_lahaut_argv(render_args({"--seconds", "0.3", "--fps", "10", "--out", name}), dir);
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    EXPECT_EQ(tree(dir), std::set<std::string>{name});
    EXPECT_EQ(file_text(dir / name).substr(4, 4), "ftyp");  // an ISO media file's first box
    fs::remove_all(dir);
  }
}

// A stand-in ffmpeg lists the arguments it was given: the output is one argument, the hidden
// temporary beside the name, behind "file:" (so a ':' in it cannot name an ffmpeg protocol).
TEST(RenderOutputNames, FfmpegGetsTheOutputAsOneArgument) {
  if (!have_display()) GTEST_SKIP() << "no DISPLAY (ctest runs this under xvfb-run -a)";
  const fs::path bin = fresh_dir("names_ffmpeg_bin");
  const fs::path log = bin / "args.log";
  {
    std::ofstream f(bin / "ffmpeg");
    f << "#!/bin/sh\nprintf '%s\\n' \"$@\" > '" << log.string() << "'\n"
      << "for last; do :; done\ncat >/dev/null\necho encoded > \"${last#file:}\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const std::string path = "PATH=" + bin.string() + ":" + std::getenv("PATH");
  for (const std::string& stem : hostile_names()) {
    const std::string name = stem + ".mp4";
    SCOPED_TRACE(name);
    const fs::path dir = fresh_dir("names_ffmpeg");
    const auto r = run_lahaut_argv(render_args({"--seconds", "0.2", "--fps", "10", "--out", name}), dir, {path});
    ASSERT_TRUE(r.exited && r.exit_code == 0) << r.err;
    EXPECT_EQ(tree(dir), std::set<std::string>{name});
    EXPECT_EQ(file_text(dir / name), "encoded\n");
    std::istringstream args(file_text(log));
    std::string last;
    for (std::string line; std::getline(args, line);) last = line;
    EXPECT_EQ(last.rfind("file:." + stem + ".partial-", 0), 0u) << last;
    EXPECT_TRUE(last.ends_with(".mp4")) << last;
    fs::remove_all(dir);
  }
  fs::remove_all(bin);
}

}  // namespace
