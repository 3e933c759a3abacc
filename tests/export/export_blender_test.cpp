// Blender 3.4's own glTF importer, headless (blender -b --factory-startup), on the up export:
// as many balloon objects as the scene has, the actions' frame range the exported frames, and
// the world positions of the house and several balloons at the first, a middle and the last frame
// those of `lahaut step` at the same times, within 1e-4 of the house's size (blender_import.py
// does Blender's part). Without blender on PATH: a skip locally, a failure under CI
// (tools/setup.sh test installs it).
#include <gtest/gtest.h>

#include <algorithm>

#include "export/export_test_support.hpp"
#include "skip_or_fail.hpp"

namespace lahaut::test {
namespace {

namespace fs = std::filesystem;

TEST(ExportBlender, ImportsUpWhereTheSimulationIs) {
  if (!on_path("blender")) LAHAUT_SKIP_OR_FAIL_IN_CI("needs blender on PATH (tools/setup.sh test)");
  const fs::path dir = fresh_dir("blender");
  const std::vector<std::string> scene = {"--scene", "up", "--balloons", "60"};
  constexpr double kSeconds = 2.0, kFps = 10.0;
  std::vector<std::string> args = {"export", "--out", "up.glb", "--seconds", "2", "--fps", "10"};
  args.insert(args.end(), scene.begin(), scene.end());
  const ToolRun e = run_lahaut(args, dir);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::vector<int> balloons = {0, 17, 31, 59};
  std::string names = "house";
  for (int b : balloons) names += ",balloon_" + std::to_string(b);
  const ToolRun b = run_program({"blender", "-b", "--factory-startup", "--python",
                             std::string(LAHAUT_EXPORT_TESTS) + "/blender_import.py", "--", "up.glb", "10",
                             "blender.json", "0,1,2", names},
                            dir);
  ASSERT_EQ(b.exit_code, 0) << b.out << b.err;
  ASSERT_TRUE(fs::exists(dir / "blender.json")) << b.out << b.err;
  const nlohmann::json j = nlohmann::json::parse(read_all(dir / "blender.json"));
  EXPECT_EQ(j["result"][0], "FINISHED");
  EXPECT_EQ(j["balloon_objects"], 60);
  ASSERT_TRUE(j["frame_start"].is_number()) << j.dump(1);
  EXPECT_EQ(j["frame_end"].get<double>() - j["frame_start"].get<double>(), kSeconds * kFps);  // 21 frames
  for (int k = 0; k <= 2; ++k) {
    const nlohmann::json s = step_at(scene, k, dir);
    ASSERT_FALSE(s.is_null());
    const double tolerance = 1e-4 * std::max({s["house_size"][0].get<double>(), s["house_size"][1].get<double>(), s["house_size"][2].get<double>()});
    const auto near = [&](const std::string& name, const nlohmann::json& want) {
      ASSERT_TRUE(j["positions"].contains(name)) << name;
      const auto& got = j["positions"][name][k];
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c + 1].get<double>(), want[c].get<double>(), tolerance) << name << " at " << k;
    };
    near("house", s["house_position"]);
    for (int i : balloons) near("balloon_" + std::to_string(i), s["balloon_positions"][i]);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lahaut::test
