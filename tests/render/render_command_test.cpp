// `lahaut render` as a user runs it: the real binary in a subprocess (under the test's own
// display), its files, exit codes and one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "asset_io/asset_paths.hpp"
#include "asset_io/image.hpp"
#include "render_test_support.hpp"

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    LAHAUT_REQUIRE_DISPLAY();
    dir_ = fs::temp_directory_path() / ("lahaut_render_cmd_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // env: a prefix such as "env -u DISPLAY"; args after `lahaut render`.
  CommandRun run(const std::string& args, const std::string& env = "") {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = env + (env.empty() ? "" : " ") + LAHAUT_EXE + " render " + args + " >" + out.string() +
                            " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  static int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
  fs::path dir_;
};

TEST_F(RenderCommand, WritesA1280x720PngOfTheUpScene) {
  const fs::path png = dir_ / "up.png";
  const CommandRun r = run("--scene up --seconds 2 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + png.string()), std::string::npos) << r.out;
  const lahaut::assets::Image img = lahaut::assets::load_image(png);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 720);
}

TEST_F(RenderCommand, JsonCarriesFramesTimingsDrawCallsAndTheStepSummary) {
  const fs::path png = dir_ / "small.png";
  const CommandRun r = run("--seconds 0.5 --frames 3 --json --width 320 --height 180 --camera side --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 3);
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["height"], 180);
  EXPECT_EQ(j["out"], png.string());
  EXPECT_GT(j["ms_per_frame_median"].get<double>(), 0.0);
  EXPECT_GT(j["draw_calls"].get<int>(), 5);
  EXPECT_EQ(j["scene"], "up");
  EXPECT_EQ(j["backend"], "custom");
  EXPECT_TRUE(j.contains("state_hash"));
  EXPECT_TRUE(j.contains("house_altitude"));
  // 0.5 s stepped, then two more frames' worth at 30 fps.
  EXPECT_NEAR(j["sim_seconds"].get<double>(), 0.5 + 2.0 / 30.0, 0.02);
  EXPECT_TRUE(fs::exists(png));
}

TEST_F(RenderCommand, ADirectoryGetsANumberedSequenceAndAnMp4IsEncoded) {
  const fs::path frames = dir_ / "frames";
  CommandRun r = run("--seconds 0.3 --fps 10 --width 160 --height 90 --out " + frames.string() + "/");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(frames / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(frames / "frame_00002.png"));
  EXPECT_FALSE(fs::exists(frames / "frame_00003.png"));
  if (lahaut::render::testing::have_display() && std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    const fs::path mp4 = dir_ / "clip.mp4";
    r = run("--seconds 0.3 --fps 10 --width 160 --height 90 --out " + mp4.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GT(fs::file_size(mp4), 100u);
  }
}

TEST_F(RenderCommand, BadInputIsOneLineAndExitCode2) {
  CommandRun r = run("--width 0 --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--width: 0 is out of range"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;

  r = run("--out /nonexistent_dir/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write /nonexistent_dir/x.png"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;

  r = run("--out " + (dir_ / "x.gif").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;

  r = run("--camera nowhere --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown camera 'nowhere'"), std::string::npos) << r.err;

  r = run("--seconds 0.1 --house-mesh /nonexistent/house.obj --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lahaut render: cannot load mesh /nonexistent/house.obj"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(RenderCommand, UserBirdMeshesDrawOrMismatchedOnesAreOneLineExit2) {
  // A user's pair that loads: copies of the generated bird, elsewhere.
  const fs::path up = dir_ / "my_up.obj", down = dir_ / "my_down.obj", tri = dir_ / "tri.obj";
  fs::copy_file(lahaut::assets::asset_path("meshes/bird_up.obj"), up);
  fs::copy_file(lahaut::assets::asset_path("meshes/bird_down.obj"), down);
  const fs::path png = dir_ / "birds.png";
  CommandRun r = run("--seconds 0.5 --json --width 320 --height 180 --bird-meshes " + up.string() + "," +
                     down.string() + " --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["birds_drawn"].get<int>(), 0) << r.out;
  EXPECT_TRUE(fs::exists(png));

  // A pair whose vertex counts differ cannot morph.
  std::ofstream(tri) << "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";
  r = run("--seconds 0.1 --bird-meshes " + up.string() + "," + tri.string() + " --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lahaut render: bird meshes " + up.string() + " and " + tri.string() + " differ: "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(" vs 3 vertices (morph targets need the same vertex order)"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));

  // Exactly two paths.
  r = run("--seconds 0.1 --bird-meshes " + up.string() + " --out " + (dir_ / "x.png").string());
  EXPECT_NE(r.exit_code, 0);
}

TEST_F(RenderCommand, AScenesMeshesResolveFromItsDirectoryAndTheOptionsOverrideThem) {
  fs::create_directories(dir_ / "scenes");
  const fs::path scene = dir_ / "scenes" / "mine.toml";
  std::ofstream(scene) << "extends = \"up\"\n[meshes]\nhouse = \"missing.obj\"\n";
  CommandRun r = run("--scene " + scene.string() + " --seconds 0.1 --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lahaut render: cannot load mesh " + (dir_ / "scenes" / "missing.obj").string()),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));

  // --house-mesh overrides the scene's key.
  const fs::path house = dir_ / "house.obj";
  fs::copy_file(lahaut::assets::asset_path("meshes/house.obj"), house);
  r = run("--scene " + scene.string() + " --seconds 0.1 --width 320 --height 180 --house-mesh " + house.string() +
          " --out " + (dir_ / "x.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "x.png"));
}

TEST_F(RenderCommand, NoDisplayOrNoFfmpegSaySoAndExit2) {
  CommandRun r = run("--seconds 0.1 --out " + (dir_ / "x.png").string(), "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lahaut render: cannot create an OpenGL 3.3 context (no display? run under xvfb-run -a)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;

  const std::string mp4 = (dir_ / "out.mp4").string();
  r = run("--seconds 0.1 --out " + mp4, "/usr/bin/env PATH=" + dir_.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lahaut render: ffmpeg not found on PATH: cannot write " + mp4 +
                       " (install ffmpeg, or use --out DIR/ for PNG frames)"),
            std::string::npos)
      << r.err;
}

}  // namespace
