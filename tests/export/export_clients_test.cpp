// Exports read by the clients people open them in, under node: the Khronos glTF-Validator reports
// no error and no warning on the exports of seed, up, flock, curtain and a scene with user meshes
// (.glb and .gltf), and three.js's GLTFLoader loads the up export with its clip, whose house and
// balloons stand where `lahaut step` puts them. The npm packages come from the export_node_clients
// fixture (tools/node_clients.sh into the build folder); without node or them, a skip locally and
// a failure under CI.
#include <gtest/gtest.h>

#include "export/export_test_support.hpp"
#include "skip_or_fail.hpp"

namespace lahaut::test {
namespace {

namespace fs = std::filesystem;

class ExportClients : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!on_path("node")) LAHAUT_SKIP_OR_FAIL_IN_CI("needs node on PATH");
    if (!fs::exists(fs::path(LAHAUT_NODE_MODULES) / "gltf-validator") ||
        !fs::exists(fs::path(LAHAUT_NODE_MODULES) / "three"))
      LAHAUT_SKIP_OR_FAIL_IN_CI("needs the node clients in " << LAHAUT_NODE_MODULES
                                                             << " (ctest's export_node_clients fixture, tools/node_clients.sh)");
    dir_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  fs::path export_file(std::vector<std::string> args, const std::string& name) {
    args.insert(args.begin(), {"export", "--out", name});
    const ToolRun r = run_lahaut(args, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir_ / name;
  }

  nlohmann::json validate(const fs::path& file) {
    const ToolRun r = run_program({"node", std::string(LAHAUT_EXPORT_TESTS) + "/validate_gltf.mjs", LAHAUT_NODE_MODULES,
                               file.string()},
                              dir_);
    EXPECT_EQ(r.exit_code, 0) << file << ":\n" << r.out << r.err;
    return r.out.empty() ? nlohmann::json{} : nlohmann::json::parse(r.out);
  }

  fs::path dir_;
};

struct ValidatedScene {
  const char* label;
  std::vector<std::string> args;
};

class ExportValidator : public ExportClients, public ::testing::WithParamInterface<ValidatedScene> {};

TEST_P(ExportValidator, NoErrorsNoWarnings) {
  std::vector<std::string> args = GetParam().args;
  if (std::string(GetParam().label) == "user_meshes") {
    // A scene naming its own meshes ([meshes], relative to the scene file): another house, balloon
    // and bird pair (its wing poses swapped), as a user's files.
    const std::string meshes = std::string(LAHAUT_SOURCE_DIR) + "/assets/meshes/";
    std::ofstream(dir_ / "mine.toml") << "extends = \"seed\"\nname = \"mine\"\n[meshes]\nhouse = \"" << meshes
                                      << "pipe.obj\"\nballoon = \"" << meshes << "balloon_low.obj\"\nbird_up = \""
                                      << meshes << "bird_down.obj\"\nbird_down = \"" << meshes << "bird_up.obj\"\n";
  }
  for (const char* ext : {".glb", ".gltf"}) {
    const nlohmann::json report = validate(export_file(args, std::string(GetParam().label) + ext));
    ASSERT_FALSE(report.is_null());
    EXPECT_EQ(report["errors"], 0) << report.dump(1);
    EXPECT_EQ(report["warnings"], 0) << report.dump(1);
    EXPECT_GT(report["info"]["animationCount"].get<int>(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ExportValidator,
    ::testing::Values(ValidatedScene{"seed", {"--scene", "seed", "--seconds", "1"}},
                      ValidatedScene{"up", {"--scene", "up", "--seconds", "1", "--fps", "15"}},
                      ValidatedScene{"up_scripted", {"--scene", "up", "--balloons", "60", "--seconds", "3", "--script"}},
                      ValidatedScene{"flock", {"--scene", "flock", "--seconds", "1"}},
                      ValidatedScene{"curtain", {"--scene", "curtain", "--seconds", "1"}},
                      ValidatedScene{"user_meshes", {"--scene", "mine.toml", "--seconds", "1"}}),
    [](const ::testing::TestParamInfo<ValidatedScene>& i) { return std::string(i.param.label); });

// three.js: the up export loads with its one clip of the export's length, every balloon a mesh,
// the strings and curtains skinned, the birds morphing; played to the first, a middle and the last
// frame, the house and three balloons are where the simulation has them.
TEST_F(ExportClients, ThreeJsLoadsUpWithItsClip) {
  const fs::path file = export_file({"--scene", "up", "--seconds", "2", "--fps", "10"}, "up.glb");
  const ToolRun r = run_program({"node", std::string(LAHAUT_EXPORT_TESTS) + "/three_load.mjs", LAHAUT_NODE_MODULES,
                             file.string(), "0,1,2", "house,balloon_0,balloon_200,balloon_399"},
                            dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["clips"].size(), 1u);
  EXPECT_EQ(j["clips"][0]["name"], "flight");
  EXPECT_NEAR(j["clips"][0]["duration"].get<double>(), 2.0, 1e-6);
  EXPECT_GT(j["clips"][0]["tracks"].get<int>(), 400);
  EXPECT_EQ(j["balloons"], 400);
  EXPECT_EQ(j["skinned"], 3);  // the strings and two curtains
  EXPECT_EQ(j["morphs"], 20);  // the birds
  EXPECT_EQ(j["cameras"], 1);
  for (int k = 0; k <= 2; ++k) {
    const nlohmann::json s = step_at({"--scene", "up"}, k, dir_);
    ASSERT_FALSE(s.is_null());
    const auto near = [&](const std::string& name, const nlohmann::json& want) {
      const auto& got = j["positions"][name][k];
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c + 1].get<double>(), want[c].get<double>(), 1e-5) << name << " at " << k;
    };
    near("house", s["house_position"]);
    for (int b : {0, 200, 399}) near("balloon_" + std::to_string(b), s["balloon_positions"][b]);
  }
}

}  // namespace
}  // namespace lahaut::test
