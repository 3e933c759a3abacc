// The real sandbox under Xvfb (Mesa's llvmpipe): ten presses of A through xdotool must leave ten
// more balloons attached in --stats-on-exit, and --screenshot-on-exit must be a 1280x720 picture
// of a scene (many colours, blue sky above the house). Skipped without xvfb-run or xdotool.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/cli_runner.hpp"
#include "skip_or_fail.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace fs = std::filesystem;

namespace {

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * w + x) * 3;
  }
};

Image load_png(const fs::path& file) {
  Image img;
  int n = 0;
  unsigned char* p = stbi_load(file.string().c_str(), &img.w, &img.h, &n, 3);
  if (p == nullptr) return img;
  img.rgb.assign(p, p + static_cast<size_t>(img.w) * img.h * 3);
  stbi_image_free(p);
  return img;
}

class SandboxGui : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("xvfb-run") || !have("xdotool")) LAHAUT_SKIP_OR_FAIL_IN_CI("needs xvfb-run and xdotool");
    dir_ = fs::temp_directory_path() / ("lahaut_sandbox_gui_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // Runs `body` (bash, in dir_) under xvfb-run; returns the body's exit status, -1 if killed.
  // The X authority file lives in dir_ (-f), so xvfb-run makes no temporary directory of its own
  // to clean up (its cleanup failing made it exit 5 once in CI), and the body's status is read
  // from a file rather than from xvfb-run, whose own failures have codes of their own.
  int xvfb(const std::string& body) {
    const fs::path script = dir_ / "drive.sh";
    const fs::path rc_file = dir_ / "drive.rc";
    std::ofstream(script) << "cd '" << dir_.string() << "'\n(\n" << body << "\n)\necho $? >'"
                          << rc_file.string() << "'\n";
    // -n from the pid: tests run in parallel by ctest do not race for the same display number.
    const std::string cmd = "timeout 600 xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800) +
                            " -f '" + (dir_ / "Xauthority").string() +
                            "' -s '-screen 0 1280x800x24' bash '" + script.string() + "' >'" +
                            (dir_ / "xvfb.log").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    if (!WIFEXITED(status)) return -1;
    std::ifstream in(rc_file);
    int rc = -1;
    if (in >> rc) return rc;
    return WEXITSTATUS(status);  // the body never finished: xvfb-run's own failure
  }
  std::string logs() const { return slurp(dir_ / "run.err") + slurp(dir_ / "xvfb.log"); }
  fs::path dir_;
};

TEST_F(SandboxGui, TenKeyPressesAddTenBalloonsAndTheScreenshotShowsTheScene) {
  // One balloon to start, eleven after the presses: seed's lift model holds up to eleven (from
  // twelve its house outruns its canopy and the soundness watch reports it: docs/robustness.md).
  const CliResult initial = run_lahaut("step --scene seed --balloons 1 --seconds 0 --json");
  ASSERT_EQ(initial.exit_code, 0) << initial.err;
  const int before = nlohmann::json::parse(initial.out)["balloons_attached"].get<int>();

  // The window must be mapped before it can take the focus (no window manager under Xvfb);
  // --quit-after counts simulated seconds, so a slow software renderer only makes it longer.
  const int rc =
      xvfb(std::string("'") + LAHAUT_EXE +
           "' run --scene seed --balloons 1 --quit-after 8 --stats-on-exit S.json --screenshot-on-exit P.png"
           " >run.out 2>run.err & pid=$!\n"
           "wid=$(timeout 120 xdotool search --sync --onlyvisible --name Lahaut | head -1)\n"
           "xdotool windowfocus --sync \"$wid\"\n"
           "for i in $(seq 10); do xdotool key a; sleep 0.1; done\n"
           "wait $pid\n");
  ASSERT_EQ(rc, 0) << logs();

  const auto stats = nlohmann::json::parse(slurp(dir_ / "S.json"));
  EXPECT_EQ(stats["balloons_attached"].get<int>(), before + 10);
  EXPECT_EQ(stats["scene"], "seed");
  EXPECT_FALSE(stats["diverged"].get<bool>());
  EXPECT_GE(stats["sim_seconds"].get<double>(), 8.0 - 1e-6);
  // The same keys as `lahaut step --json`, and the sandbox's frames.
  const auto step = nlohmann::json::parse(initial.out);
  for (const auto& [key, value] : step.items()) EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_EQ(stats.size(), step.size() + 1);
  const auto& frames = stats["sandbox"];
  EXPECT_GT(frames["frames"].get<int>(), 10);
  EXPECT_GT(frames["fps_median"].get<double>(), 0.0);
  EXPECT_NEAR(frames["fps_median"].get<double>() * frames["frame_interval_ms_median"].get<double>(), 1e3, 1e-6);
  // A frame's interval holds its work (medians of two lists: a little slack).
  EXPECT_GE(frames["frame_interval_ms_median"].get<double>(), 0.95 * frames["frame_ms_median"].get<double>());
  EXPECT_GE(frames["steps_per_frame_median"].get<double>(), 0.0);
  EXPECT_EQ(frames["samples"].get<int>(), 4);  // seed is no crowd
  // The physics advances and never runs ahead of the wall clock. How close to it it keeps is a
  // speed, which tests do not assert (it fell to 0.49 on a loaded machine).
  EXPECT_GT(frames["sim_speed"].get<double>(), 0.0);
  EXPECT_LT(frames["sim_speed"].get<double>(), 1.1);

  const Image img = load_png(dir_ / "P.png");
  ASSERT_GT(img.w, 0) << "P.png did not load";
  EXPECT_NEAR(img.w, 1280, 16);
  EXPECT_NEAR(img.h, 720, 16);
  std::set<int> colours;
  for (int y = 0; y < img.h; y += 4)
    for (int x = 0; x < img.w; x += 4) {
      const unsigned char* p = img.at(x, y);
      colours.insert((p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3));
    }
  EXPECT_GT(colours.size(), 200u) << "a nearly blank picture";
  // Sky: the top band of the scene view (right of the side panel), mostly blue.
  int blue = 0, total = 0;
  for (int y = img.h / 20; y < img.h / 6; y += 2)
    for (int x = img.w * 3 / 10; x < img.w * 7 / 10; x += 2) {
      const unsigned char* p = img.at(x, y);
      blue += p[2] > p[0] + 25 && p[2] >= p[1];
      ++total;
    }
  EXPECT_GT(blue, total / 3) << blue << " of " << total << " sky pixels are blue";
}

// A diverging scene: the sandbox pauses (so --quit-after counts wall seconds and still ends),
// the stats say why, and the exit code is 3 as for `lahaut step`.
TEST_F(SandboxGui, DivergencePausesAndExitsThree) {
  std::ofstream(dir_ / "diverge.toml")
      << "extends = \"seed\"\n[curtains]\nstiffness = 1e6\nmax_substep = 0.05\n";
  const int rc =
      xvfb(std::string("'") + LAHAUT_EXE +
           "' run --scene diverge.toml --quit-after 2 --stats-on-exit S.json >run.out 2>run.err\n");
  ASSERT_EQ(rc, 3) << logs();
  const auto stats = nlohmann::json::parse(slurp(dir_ / "S.json"));
  EXPECT_TRUE(stats["diverged"].get<bool>());
  EXPECT_NE(stats["divergence"].get<std::string>().find("curtain"), std::string::npos)
      << stats["divergence"];
}

// Left alone, the sandbox is the headless simulation grouped into frames: after the same number
// of fixed steps it reaches the state `lahaut step` reaches, whatever its frame rate.
TEST_F(SandboxGui, SameStateAsStepAfterTheSameSteps) {
  const int rc = xvfb(
      std::string("'") + LAHAUT_EXE +
      "' run --scene seed --quit-after 2 --fps-cap 20 --stats-on-exit S.json >run.out 2>run.err\n");
  ASSERT_EQ(rc, 0) << logs();
  const auto stats = nlohmann::json::parse(slurp(dir_ / "S.json"));
  const long steps = stats["steps"].get<long>();
  ASSERT_GE(steps, 120);
  const double seconds = static_cast<double>(steps) * stats["dt"].get<double>();
  char arg[64];
  std::snprintf(arg, sizeof arg, "%.9f", seconds);
  const CliResult step = run_lahaut(std::string("step --scene seed --json --seconds ") + arg);
  ASSERT_EQ(step.exit_code, 0) << step.err;
  const auto j = nlohmann::json::parse(step.out);
  EXPECT_EQ(j["steps"].get<long>(), steps);
  EXPECT_EQ(j["state_hash"], stats["state_hash"]);
}

}  // namespace
