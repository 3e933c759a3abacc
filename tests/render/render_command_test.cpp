// `lahaut render` as a user runs it: the real binary in a subprocess (under the test's own
// display), its files (decoded: pictures of the scene; the mp4's frames counted by ffprobe),
// exit codes and one-line errors.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "asset_io/asset_paths.hpp"
#include "asset_io/image.hpp"
#include "render_test_support.hpp"
#include "skip_or_fail.hpp"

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

extern "C" char** environ;

// A program found on PATH (without a shell), or empty.
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / name).c_str(), X_OK) == 0) return (fs::path(d) / name).string();
  return {};
}

// Runs argv[0] with argv (no shell) and returns its exit code and stdout.
CommandRun run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int out[2];
  CommandRun r;
  if (::pipe(out) != 0) return r;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  char buf[4096];
  for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) > 0;) r.out.append(buf, static_cast<size_t>(n));
  ::close(out[0]);
  if (spawned != 0) return r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A picture of the scene from the default camera, not one flat colour: sky (blue over red) along
// the top row, lawn (green over red and blue) along the bottom row, and the canopy's saturated
// colours in between in many hues.
void expect_a_picture_of_the_scene(const lahaut::assets::Image& img, const std::string& what) {
  using lahaut::render::testing::hue;
  using lahaut::render::testing::saturation;
  ASSERT_GT(img.width, 0) << what << ": not a PNG";
  auto at = [&](int x, int y) {
    const uint8_t* p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
  };
  int sky = 0, lawn = 0;
  for (int x = 0; x < img.width; ++x) {
    const glm::vec3 top = at(x, 0), bottom = at(x, img.height - 1);
    sky += top.b > top.r + 0.1f;
    lawn += bottom.g > bottom.r + 0.05f && bottom.g > bottom.b + 0.05f;
  }
  EXPECT_GT(sky, img.width * 9 / 10) << what << ": the top row is not sky";
  EXPECT_GT(lawn, img.width * 9 / 10) << what << ": the bottom row is not lawn";
  std::set<int> hues;  // 30-degree bins of the saturated pixels
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (const glm::vec3 c = at(x, y); saturation(c) > 0.5f && std::max({c.r, c.g, c.b}) > 0.3f)
        hues.insert(static_cast<int>(hue(c) / 30.0f));
  EXPECT_GE(hues.size(), 6u) << what << ": too few colours for the canopy";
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
  expect_a_picture_of_the_scene(img, png.string());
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
  const lahaut::assets::Image img = lahaut::assets::load_image(png);  // the last of the 3 frames
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 180);
  expect_a_picture_of_the_scene(img, png.string());
}

TEST_F(RenderCommand, ADirectoryGetsANumberedSequence) {
  // 0.3 s at 10 fps: frames 0, 1 and 2, each a picture of the scene at the size asked.
  const fs::path frames = dir_ / "frames";
  CommandRun r = run("--seconds 0.3 --fps 10 --width 160 --height 90 --out " + frames.string() + "/");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(frames)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
  for (const std::string& name : names) {
    const lahaut::assets::Image img = lahaut::assets::load_image(frames / name);
    EXPECT_EQ(img.width, 160) << name;
    EXPECT_EQ(img.height, 90) << name;
    expect_a_picture_of_the_scene(img, name);
  }
}

TEST_F(RenderCommand, AnMp4HoldsTheFramesAsked) {
  const std::string ffprobe = on_path("ffprobe");
  if (on_path("ffmpeg").empty() || ffprobe.empty()) LAHAUT_SKIP_OR_FAIL_IN_CI("needs ffmpeg and ffprobe on PATH");
  const fs::path mp4 = dir_ / "clip.mp4";
  const CommandRun r = run("--seconds 0.5 --frames 7 --fps 10 --width 160 --height 90 --json --out " + mp4.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["frames"], 7) << r.out;
  // ffprobe decodes the whole stream and counts its frames, and reads its size and rate.
  const CommandRun probe =
      run_program({ffprobe, "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                   "stream=nb_read_frames,width,height,r_frame_rate", "-of", "json", mp4.string()});
  ASSERT_EQ(probe.exit_code, 0) << probe.out;
  const nlohmann::json streams = nlohmann::json::parse(probe.out)["streams"];
  ASSERT_EQ(streams.size(), 1u) << probe.out;
  EXPECT_EQ(streams[0]["nb_read_frames"], "7") << probe.out;
  EXPECT_EQ(streams[0]["width"], 160);
  EXPECT_EQ(streams[0]["height"], 90);
  EXPECT_EQ(streams[0]["r_frame_rate"], "10/1");
  std::set<std::string> left;  // the clip, and no hidden partial file beside it
  for (const auto& e : fs::directory_iterator(dir_)) left.insert(e.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{"clip.mp4", "stdout", "stderr"}));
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
  // The house mesh shapes the physics: it is read with the scene, as by every command (lahaut: ...).
  EXPECT_NE(r.err.find("lahaut: cannot load mesh /nonexistent/house.obj"), std::string::npos) << r.err;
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
  EXPECT_NE(r.err.find("lahaut: cannot load mesh " + (dir_ / "scenes" / "missing.obj").string() +
                       ": file not found ([meshes] house of scene " + scene.string() + ")"),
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
