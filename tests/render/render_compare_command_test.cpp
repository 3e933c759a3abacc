// The sandbox's comparison view, run as a user runs it (`lahaut run --compare split|ghost` under
// the test's display): both backends step the same scene in lockstep (the --stats-on-exit JSON
// carries both, with the same steps), the split screenshot shows balloons in both halves, and
// the renderer's ghost pass draws the second snapshot over the first.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "asset_io/image.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

namespace fs = std::filesystem;
using namespace testing;

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    LAHAUT_REQUIRE_DISPLAY();
    dir_ = fs::temp_directory_path() / ("lahaut_compare_cmd_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  int run(const std::string& args) {
    const std::string cmd = std::string(LAHAUT_EXE) + " run " + args + " >" + (dir_ / "out").string() + " 2>" +
                            (dir_ / "err").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  nlohmann::json stats() const {
    std::ifstream in(dir_ / "s.json");
    return nlohmann::json::parse(in);
  }
  fs::path dir_;
};

// Saturated pixels (balloon colours) in the upper half of the columns [x0, x1) (above the house).
int saturated(const assets::Image& img, int x0, int x1) {
  int n = 0;
  for (int y = 0; y < img.height / 2; y += 2)
    for (int x = x0; x < x1; x += 2) {
      const uint8_t* p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      const glm::vec3 c(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
      if (saturation(c) > 0.45f && hue_distance(hue(c), 215.0f) > 25.0f) ++n;  // not the sky's blue
    }
  return n;
}

TEST_F(CompareCommand, SplitRunsBothBackendsInLockstepAndDrawsBothHalves) {
  const std::string args = "--scene seed --compare split --quit-after 1 --no-vsync --stats-on-exit " +
                           (dir_ / "s.json").string() + " --screenshot-on-exit " + (dir_ / "p.png").string();
  ASSERT_EQ(run(args), 0);
  const nlohmann::json j = stats();
  ASSERT_TRUE(j.contains("compare")) << j.dump();
  const nlohmann::json& c = j["compare"];
  EXPECT_EQ(c["mode"], "split");
  ASSERT_TRUE(c.contains("custom") && c.contains("bullet")) << c.dump();
  EXPECT_EQ(c["custom"]["backend"], "custom");
  EXPECT_EQ(c["bullet"]["backend"], "bullet");
  EXPECT_EQ(c["custom"]["steps"], c["bullet"]["steps"]);
  EXPECT_GE(c["custom"]["steps"].get<int>(), 55);  // 1 s at dt 1/60
  EXPECT_EQ(c["custom"]["state_hash"], j["state_hash"]) << "the sandbox's own simulation is the custom one";
  EXPECT_EQ(c["bullet"]["balloons_attached"], c["custom"]["balloons_attached"]);
  // The seed scene's red and yellow balloons (the blue one is left out with the sky) in both
  // halves of the scene, right of the 360-pixel panel: each balloon is some 250 samples.
  const assets::Image img = assets::load_image(dir_ / "p.png");
  const int mid = (360 + img.width) / 2;
  EXPECT_GT(saturated(img, 360, mid), 200);
  EXPECT_GT(saturated(img, mid, img.width), 200);
}

TEST_F(CompareCommand, GhostCarriesBothBackendsAndABadModeIsExit2) {
  ASSERT_EQ(run("--scene balloon --compare ghost --quit-after 0.5 --no-vsync --stats-on-exit " +
                (dir_ / "s.json").string()),
            0);
  const nlohmann::json j = stats();
  EXPECT_EQ(j["compare"]["mode"], "ghost");
  EXPECT_TRUE(j["compare"].contains("custom") && j["compare"].contains("bullet")) << j.dump();
  EXPECT_EQ(run("--scene seed --compare sideways --quit-after 0.1"), 2);
  std::ifstream err(dir_ / "err");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("--compare"), std::string::npos) << text;
}

TEST_F(CompareCommand, TheGhostPassDrawsTheSecondSnapshotOverTheFirst) {
  assets::set_warning_stream(nullptr);
  context();
  SceneRenderer renderer;
  const glm::vec3 house{0.0f};
  const WorldSnapshot a = hand_made_snapshot(house, {{-2.0f, 7.0f, 0.0f}}, {{0.86f, 0.08f, 0.10f}}, 0.6f);
  const WorldSnapshot b = hand_made_snapshot(house, {{2.0f, 7.0f, 0.0f}}, {{0.10f, 0.70f, 0.15f}}, 0.6f);
  const Camera cam = *camera_preset("default", a, 640.0f / 360.0f);
  OffscreenTarget target(640, 360, 4);
  target.bind();
  renderer.draw(a, cam, {0, 0, 640, 360});
  const Picture plain{640, 360, target.read_rgb()};
  const int calls = renderer.stats().draw_calls;
  target.bind();
  renderer.draw(a, cam, {0, 0, 640, 360});
  renderer.draw_ghost(b, cam, {0, 0, 640, 360});
  const Picture ghosted{640, 360, target.read_rgb()};
  EXPECT_GT(renderer.stats().draw_calls, calls);
  const auto at_b = project_to_pixel(cam, 640, 360, b.balloons[0].position);
  const auto at_a = project_to_pixel(cam, 640, 360, a.balloons[0].position);
  ASSERT_TRUE(at_a && at_b);
  // Green shows through where the ghost balloon is, the first balloon is still red.
  const glm::vec3 g = linear(ghosted.mean(static_cast<int>(at_b->x), static_cast<int>(at_b->y), 1));
  const glm::vec3 before = linear(plain.mean(static_cast<int>(at_b->x), static_cast<int>(at_b->y), 1));
  EXPECT_GT(g.g - g.b, before.g - before.b + 0.05f) << describe(g) << " over " << describe(before);
  const glm::vec3 r = linear(ghosted.mean(static_cast<int>(at_a->x), static_cast<int>(at_a->y), 1));
  EXPECT_LT(hue_distance(hue(r), 0.0f), 25.0f) << describe(r);
}

}  // namespace
}  // namespace lahaut::render
