// `lahaut export` as a user runs it, its file read back with Debian's tinygltf: the keys are the
// simulation's own states (against `lahaut step` at the same times), the same scene and seed give
// the same bytes, released balloons fly away and vanish without disturbing the others' tracks,
// the size options take out what they say, and a divergence leaves no file.
#include <gtest/gtest.h>

#include <cmath>

#include "export/export_test_support.hpp"

namespace lahaut::test {
namespace {

namespace fs = std::filesystem;

class ExportCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { fs::remove_all(dir_); }

  tinygltf::Model exported(const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> all = {"export", "--out", (dir_ / name).string()};
    all.insert(all.end(), args.begin(), args.end());
    const ToolRun r = run_lahaut(all, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    tinygltf::Model m;
    std::string why;
    EXPECT_TRUE(load_gltf(dir_ / name, m, why)) << why;
    return m;
  }

  fs::path dir_;
};

TEST_F(ExportCommand, TheSameSceneAndSeedGiveTheSameBytes) {
  for (const char* name : {"a.glb", "b.glb"})
    ASSERT_EQ(run_lahaut({"export", "--scene", "seed", "--seconds", "1", "--out", name}, dir_).exit_code, 0);
  ASSERT_EQ(run_lahaut({"export", "--scene", "seed", "--seconds", "1", "--seed", "7", "--out", "c.glb"}, dir_).exit_code, 0);
  const std::string a = read_all(dir_ / "a.glb"), b = read_all(dir_ / "b.glb"), c = read_all(dir_ / "c.glb");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "two exports of the same scene and seed differ";
  EXPECT_FALSE(a == c) << "another seed gave the same file";
}

// The house's and every balloon's keys are the states `lahaut step` reaches at those times, and
// asset.extras names the run.
TEST_F(ExportCommand, KeysAreTheSimulationsStates) {
  const tinygltf::Model m = exported({"--scene", "seed", "--seconds", "2", "--fps", "10"}, "seed.glb");
  const tinygltf::Value& x = m.asset.extras;
  ASSERT_TRUE(x.IsObject());
  EXPECT_EQ(x.Get("scene").Get<std::string>(), "seed");
  EXPECT_EQ(x.Get("seed").Get<std::string>(), "1");
  EXPECT_EQ(x.Get("backend").Get<std::string>(), "custom");
  EXPECT_FALSE(x.Get("lahaut_version").Get<std::string>().empty());
  ASSERT_EQ(m.animations.size(), 1u);
  const int house = node_named(m, "house");
  ASSERT_GE(house, 0);
  int input = -1;
  const std::vector<float> hp = floats(m, channel_output(m, house, "translation", &input));
  const std::vector<float> t = floats(m, input);
  ASSERT_EQ(t.size(), 21u);  // 0, 0.1, ..., 2
  EXPECT_FLOAT_EQ(t.back(), 2.0f);
  for (size_t k : {size_t{5}, size_t{20}}) {
    const nlohmann::json s = step_at({"--scene", "seed"}, t[k], dir_);
    ASSERT_FALSE(s.is_null());
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(hp[3 * k + c], s["house_position"][c].get<float>()) << k;
    const auto& balloons = s["balloon_positions"];
    ASSERT_EQ(balloons.size(), 5u);
    for (size_t b = 0; b < balloons.size(); ++b) {
      const std::vector<float> bp = floats(m, channel_output(m, node_named(m, "balloon_" + std::to_string(b)), "translation"));
      for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(bp[3 * k + c], balloons[b][c].get<float>()) << b << " at " << k;
    }
  }
}

// From a saved state (`step --save-state`): frame 0 is that state, and frame k the state `step
// --load-state` reaches k / fps later.
TEST_F(ExportCommand, AFlightCanStartFromASavedState) {
  ASSERT_EQ(run_lahaut({"step", "--scene", "seed", "--seconds", "1", "--save-state", "s.state"}, dir_).exit_code, 0);
  const tinygltf::Model m = exported({"--load-state", (dir_ / "s.state").string(), "--seconds", "1", "--fps", "10"}, "l.glb");
  EXPECT_NEAR(m.asset.extras.Get("start_time").GetNumberAsDouble(), 1.0, 1e-9);
  const int house = node_named(m, "house");
  const std::vector<float> hp = floats(m, channel_output(m, house, "translation"));
  ASSERT_EQ(hp.size(), 3u * 11u);
  const ToolRun r = run_lahaut({"step", "--load-state", "s.state", "--seconds", "1", "--json"}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(r.out);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(hp[30 + c], s["house_position"][c].get<float>());
  const ToolRun refused = run_lahaut({"export", "--load-state", "s.state", "--seed", "3", "--out", "x.glb"}, dir_);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--seed cannot change them"), std::string::npos) << refused.err;
}

TEST_F(ExportCommand, ScaleIsMetresPerSceneUnit) {
  const tinygltf::Model one = exported({"--scene", "seed", "--seconds", "1"}, "one.glb");
  const tinygltf::Model two = exported({"--scene", "seed", "--seconds", "1", "--scale", "2.5"}, "two.glb");
  const std::vector<float> a = floats(one, channel_output(one, node_named(one, "balloon_1"), "translation"));
  const std::vector<float> b = floats(two, channel_output(two, node_named(two, "balloon_1"), "translation"));
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], 2.5f * a[i], 1e-5f * std::abs(b[i]) + 1e-6f);
  EXPECT_NEAR(two.nodes[static_cast<size_t>(node_named(two, "balloon_1"))].scale[0],
              2.5 * one.nodes[static_cast<size_t>(node_named(one, "balloon_1"))].scale[0], 1e-6);
}

// compare's script releases a third of the balloons at 2T/3; after the free lifetime (5 s in
// seed) they leave the world: their scale steps to 0, and no other balloon's track jumps.
TEST_F(ExportCommand, ReleasedBalloonsFlyAwayThenVanish) {
  const tinygltf::Model m = exported({"--scene", "seed", "--seconds", "18", "--fps", "10", "--script"}, "s.glb");
  int vanished = 0;
  for (int b = 0; b < 5; ++b) {
    const int node = node_named(m, "balloon_" + std::to_string(b));
    ASSERT_GE(node, 0);
    const std::vector<float> p = floats(m, channel_output(m, node, "translation"));
    const int scale = channel_output(m, node, "scale");
    if (scale >= 0) {
      const std::vector<float> s = floats(m, scale);
      EXPECT_GT(s.front(), 0.0f);
      EXPECT_EQ(s.back(), 0.0f);
      ++vanished;
    }
    float worst = 0.0f;
    for (size_t k = 3; k + 3 <= p.size(); k += 3)
      worst = std::max(worst, std::hypot(p[k] - p[k - 3], p[k + 1] - p[k - 2], p[k + 2] - p[k - 1]));
    EXPECT_LT(worst, 1.0f) << "balloon " << b << " jumps (identities mixed up)";
  }
  EXPECT_EQ(vanished, 2);  // (5 + 1) / 3 released at 12 s, gone 5 s later
}

// Balloons added mid-flight (--add TIME:COUNT, as the sandbox's Add button) get nodes of their
// own that show from the first frame after the step that added them (scale 0 before), near the
// chimney, and their strings; the balloons there from the start keep theirs unmoved by it.
TEST_F(ExportCommand, AddedBalloonsAppearWhenTheyAreAdded) {
  const tinygltf::Model m = exported({"--scene", "seed", "--seconds", "1", "--fps", "10", "--add", "0.5:3"}, "a.glb");
  int joints = 0;
  for (const tinygltf::Skin& s : m.skins)
    if (s.name.rfind("strings_", 0) == 0) joints += static_cast<int>(s.joints.size());
  EXPECT_EQ(joints, 8 * 8);
  for (int b = 5; b < 8; ++b) {
    const int node = node_named(m, "balloon_" + std::to_string(b));
    ASSERT_GE(node, 0) << b;
    EXPECT_EQ(m.nodes[static_cast<size_t>(node)].scale[0], 0.0);  // not there at frame 0
    const std::vector<float> scale = floats(m, channel_output(m, node, "scale"));
    ASSERT_EQ(scale.size(), 3u * 11u);
    for (size_t k = 0; k < 11; ++k)  // added by the step starting at 0.5 s: there from 0.6 s
      EXPECT_EQ(scale[3 * k] > 0.0f, k >= 6) << "balloon " << b << " at frame " << k;
    const std::vector<float> p = floats(m, channel_output(m, node, "translation"));
    const std::vector<float> house = floats(m, channel_output(m, node_named(m, "house"), "translation"));
    const float dy = p[3 * 6 + 1] - house[3 * 6 + 1];
    EXPECT_GT(dy, 2.0f);  // spawned above the chimney (2.9 up the house), not somewhere else
    EXPECT_LT(dy, 5.0f);
  }
  EXPECT_LT(node_named(m, "balloon_8"), 0);
  const ToolRun late = run_lahaut({"export", "--scene", "seed", "--seconds", "1", "--add", "3:1", "--out", "x.glb"}, dir_);
  EXPECT_EQ(late.exit_code, 2);
  EXPECT_NE(late.err.find("--add: '3:1'"), std::string::npos) << late.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.glb"));
}

TEST_F(ExportCommand, SizeOptionsTakeOutWhatTheySay) {
  const tinygltf::Model m = exported(
      {"--scene", "up", "--balloons", "30", "--seconds", "0.5", "--max-balloons", "10", "--strings", "3",
       "--string-points", "5", "--canopy-every", "3"},
      "s.glb");
  int balloons = 0, joints = 0;
  for (const tinygltf::Node& n : m.nodes) balloons += n.name.rfind("balloon_", 0) == 0;
  for (const tinygltf::Skin& s : m.skins)
    if (s.name.rfind("strings_", 0) == 0) joints += static_cast<int>(s.joints.size());
  EXPECT_EQ(balloons, 10);
  EXPECT_EQ(joints, 3 * 5);
  int input = -1;
  channel_output(m, node_named(m, "balloon_0"), "translation", &input);
  ASSERT_GE(input, 0);
  EXPECT_EQ(m.accessors[static_cast<size_t>(input)].count, 6u);  // frames 0, 3, ..., 15 of 0..15
  const tinygltf::Model none = exported({"--scene", "seed", "--seconds", "0.5", "--strings", "none"}, "n.glb");
  for (const tinygltf::Skin& s : none.skins) EXPECT_NE(s.name.rfind("strings_", 0), 0u) << s.name;
}

TEST_F(ExportCommand, BirdsFlapThroughTwoMorphTargets) {
  const tinygltf::Model m = exported({"--scene", "flock", "--seconds", "1"}, "f.glb");
  const int bird = node_named(m, "bird_0");
  ASSERT_GE(bird, 0);
  const tinygltf::Mesh& mesh = m.meshes[static_cast<size_t>(m.nodes[static_cast<size_t>(bird)].mesh)];
  ASSERT_EQ(mesh.primitives[0].targets.size(), 2u);
  const std::vector<float> w = floats(m, channel_output(m, bird, "weights"));
  ASSERT_EQ(w.size(), 2u * 31u);
  float lo = 1e9f, hi = -1e9f;
  for (size_t k = 0; k < w.size(); k += 2) {
    EXPECT_NEAR(w[k] + w[k + 1], 1.0f, 1e-6f);  // (1 - flap, flap)
    lo = std::min(lo, w[k + 1]);
    hi = std::max(hi, w[k + 1]);
  }
  EXPECT_GT(hi - lo, 0.5f) << "the wings do not beat";  // 2 beats a second
}

TEST_F(ExportCommand, ADivergenceExitsThreeAndLeavesNoFile) {
  std::ofstream(dir_ / "diverge.toml") << "extends = \"seed\"\n[curtains]\nstiffness = 1e6\n";
  const ToolRun r = run_lahaut({"export", "--scene", "diverge.toml", "--seconds", "1", "--out", "x.glb"}, dir_);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no file written"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename(), "diverge.toml");
}

TEST_F(ExportCommand, NothingOnAPipeButTheSummary) {
  const ToolRun r = run_lahaut({"export", "--scene", "seed", "--seconds", "0.5", "--out", "x.gltf", "--json"}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // stderr is a file here: no progress line
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 16);
  EXPECT_EQ(j["balloons"], 5);
  EXPECT_EQ(j["bytes"].get<size_t>(), fs::file_size(dir_ / "x.gltf"));
}

}  // namespace
}  // namespace lahaut::test
