// The animation layer as drawn: the birds in one instanced draw whatever their count, dark where
// they project against the sky; the smoke and flame billboards in one instanced draw, the smoke
// greyish by the pipe mouth; the pipes placed and deformed by the AnimSnapshot.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <iostream>

#include "anim/anim_world.hpp"
#include "render/bird_batch.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 640, kH = 360;

class AnimPictures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have_display()) return;
    assets::set_warning_stream(nullptr);
    context();
    renderer_ = new SceneRenderer();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  void SetUp() override { LAHAUT_REQUIRE_DISPLAY(); }
  static SceneRenderer& renderer() { return *renderer_; }
  static SceneRenderer* renderer_;
};
SceneRenderer* AnimPictures::renderer_ = nullptr;

Picture draw_anim(SceneRenderer& r, const WorldSnapshot& s, const AnimSnapshot* anim, const Camera& cam) {
  OffscreenTarget target(kW, kH, 4);
  target.bind();
  r.draw(s, cam, {0, 0, kW, kH}, anim);
  Picture pic{kW, kH, target.read_rgb()};
  if (const char* dir = std::getenv("LAHAUT_TEST_PICTURES"); dir != nullptr && *dir != '\0') {
    static int n = 0;
    char name[32];
    std::snprintf(name, sizeof name, "/anim_%03d.png", n++);
    assets::write_png(std::string(dir) + name, kW, kH, pic.rgb);
  }
  return pic;
}

// n birds on a horizontal grid 12 up, wings level (flap 0.5), seen from below.
AnimSnapshot bird_grid(int n, float spacing, float scale) {
  AnimSnapshot a;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(n))));
  for (int i = 0; i < n; ++i) {
    AnimBird b;
    b.position = glm::vec3(30.0f, 12.0f, 30.0f) +
                 glm::vec3((i % side - 0.5f * (side - 1)) * spacing, 0.0f, (i / side - 0.5f * (side - 1)) * spacing);
    b.flap = 0.5f;
    b.scale = scale;
    a.birds.push_back(b);
  }
  return a;
}

Camera looking_up() {
  Camera cam;
  cam.eye = {30.0f, 1.0f, 30.0f};  // beside the house, looking straight up
  cam.target = {30.0f, 20.0f, 30.0f};
  cam.up = {0.0f, 0.0f, -1.0f};
  cam.fov_y_deg = 50.0f;
  return cam;
}

TEST_F(AnimPictures, BirdsAreOneInstancedDrawWhateverTheirCount) {
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  AnimSnapshot none, one = bird_grid(1, 1.0f, 0.5f), many = bird_grid(400, 0.6f, 0.3f);
  const Camera cam = *camera_preset("default", s, static_cast<float>(kW) / kH);
  draw_anim(renderer(), s, &none, cam);
  const FrameStats a = renderer().stats();
  draw_anim(renderer(), s, &one, cam);
  const FrameStats b = renderer().stats();
  draw_anim(renderer(), s, &many, cam);
  const FrameStats c = renderer().stats();
  EXPECT_EQ(a.birds_drawn, 0);
  EXPECT_EQ(b.birds_drawn, 1);
  EXPECT_EQ(c.birds_drawn, 400);
  EXPECT_EQ(b.draw_calls, a.draw_calls + 2);  // one in the colour pass, one in the shadow pass
  EXPECT_EQ(b.shadow_draw_calls, a.shadow_draw_calls + 1);
  EXPECT_EQ(c.draw_calls, b.draw_calls);
  EXPECT_GT(c.triangles, b.triangles);
}

TEST_F(AnimPictures, BirdsAreDarkWhereTheyProjectAgainstTheSky) {
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  const AnimSnapshot birds = bird_grid(9, 3.0f, 1.0f);
  const Camera cam = looking_up();
  const Picture sky = draw_anim(renderer(), s, nullptr, cam), with = draw_anim(renderer(), s, &birds, cam);
  int checked = 0;
  for (const AnimBird& b : birds.birds) {
    // The body's middle (model z ~ 0, a little forward of the wings' root).
    const auto p = project_to_pixel(cam, kW, kH, b.position + glm::vec3(0.0f, 0.0f, 0.05f));
    ASSERT_TRUE(p);
    const int x = static_cast<int>(p->x), y = static_cast<int>(p->y);
    if (x < 2 || y < 2 || x > kW - 3 || y > kH - 3) continue;
    ++checked;
    const float seen = luminance(linear(with.mean(x, y, 1))), behind = luminance(linear(sky.mean(x, y, 1)));
    EXPECT_LT(seen, 0.4f * behind) << "bird at pixel (" << x << ", " << y << "): " << describe(with.mean(x, y, 1));
    EXPECT_GT(behind, 0.1f) << "sky at pixel (" << x << ", " << y << "): " << describe(sky.mean(x, y, 1));
  }
  EXPECT_GE(checked, 6);
}

TEST_F(AnimPictures, TheFlapWeightMovesTheWings) {
  // Seen from the front, wings up and wings down cover different pixels beside the body.
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  AnimSnapshot up, down;
  AnimBird b;
  b.position = {0.0f, 12.0f, 0.0f};
  b.scale = 2.0f;
  b.flap = 0.0f;
  up.birds.push_back(b);
  b.flap = 1.0f;
  down.birds.push_back(b);
  Camera cam;
  cam.eye = {0.0f, 12.0f, 8.0f};
  cam.target = {0.0f, 12.0f, 0.0f};
  cam.fov_y_deg = 30.0f;
  const Picture a = draw_anim(renderer(), s, &up, cam), c = draw_anim(renderer(), s, &down, cam);
  const Picture bare = draw_anim(renderer(), s, nullptr, cam);
  // Pixels the bird covers (they differ from the birdless picture), above or below its centre.
  const auto count_dark = [&](const Picture& p, bool upper) {
    int n = 0;
    for (int y = upper ? 0 : p.height / 2; y < (upper ? p.height / 2 : p.height); ++y)
      for (int x = 0; x < p.width; ++x) n += glm::length(p.at(x, y) - bare.at(x, y)) > 0.15f;
    return n;
  };
  // Up: more dark pixels above the body's level than down, and the other way round.
  EXPECT_GT(count_dark(a, true) - count_dark(a, false), count_dark(c, true) - count_dark(c, false) + 50);
}

// The idle exhaust of a house on the ground after a few seconds: the anim library's own.
AnimSnapshot idle_exhaust(float seconds, bool motor) {
  anim::AnimSpec spec;
  spec.flock.count = 0;
  spec.exhaust.pipes = {{{-0.9f, 0.4f, -1.5f}, {0.0f, 0.0f, -1.0f}, 0.07f, 0.5f, 0.0f},
                        {{0.9f, 0.4f, -1.5f}, {0.0f, 0.0f, -1.0f}, 0.07f, 0.5f, 0.5f}};
  spec.exhaust.smoke_size0 = 0.12f;
  spec.exhaust.smoke_size1 = 0.8f;
  anim::AnimWorld world(spec, 0.0f);
  WorldSnapshot snap;
  snap.clear();
  snap.house_size = {4.4f, 2.4f, 3.0f};
  if (motor) snap.thrust = {0.0f, 0.0f, 1.0f};
  for (int i = 0; i < static_cast<int>(seconds * 60.0f); ++i) world.step(1.0 / 60.0, snap);
  AnimSnapshot out;
  world.snapshot(out);
  return out;
}

Camera behind_the_house() {
  Camera cam;
  cam.eye = {2.5f, 1.8f, -7.5f};
  cam.target = {0.0f, 0.9f, -2.5f};
  return cam;
}

TEST_F(AnimPictures, BillboardsAreOneInstancedDraw) {
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  AnimSnapshot few, lots;
  for (int i = 0; i < 2000; ++i) {
    AnimBillboard b{{0.01f * i, 1.0f + 0.001f * i, -2.5f}, 0.3f, {0.6f, 0.6f, 0.6f, 0.5f}, 0.0f};
    if (i < 3) few.billboards.push_back(b);
    lots.billboards.push_back(b);
  }
  AnimSnapshot none;
  const Camera cam = behind_the_house();
  draw_anim(renderer(), s, &none, cam);
  const FrameStats a = renderer().stats();
  draw_anim(renderer(), s, &few, cam);
  const FrameStats b = renderer().stats();
  draw_anim(renderer(), s, &lots, cam);
  const FrameStats c = renderer().stats();
  EXPECT_EQ(b.billboards_drawn, 3);
  EXPECT_EQ(c.billboards_drawn, 2000);
  EXPECT_EQ(b.draw_calls, a.draw_calls + 1);
  EXPECT_EQ(c.draw_calls, b.draw_calls);
  EXPECT_EQ(b.shadow_draw_calls, a.shadow_draw_calls);  // particles cast no shadow
}

TEST_F(AnimPictures, IdleSmokeIsGreyishNearThePipeMouth) {
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  AnimSnapshot smoke = idle_exhaust(3.0f, false), pipes_only = smoke;
  pipes_only.billboards.clear();
  ASSERT_GT(smoke.billboards.size(), 4u);
  const Camera cam = behind_the_house();
  const Picture with = draw_anim(renderer(), s, &smoke, cam), without = draw_anim(renderer(), s, &pipes_only, cam);
  // The densest puffs: billboards within a metre of a mouth, at least half opaque still.
  int checked = 0, grey = 0;
  for (const AnimBillboard& b : smoke.billboards) {
    bool near_mouth = false;
    for (const AnimPipe& p : smoke.pipes) near_mouth |= glm::length(b.position - (p.base + p.axis * p.length)) < 1.0f;
    if (!near_mouth || b.color.a < 0.25f) continue;
    const auto px = project_to_pixel(cam, kW, kH, b.position);
    if (!px || px->x < 2 || px->y < 2 || px->x > kW - 3 || px->y > kH - 3) continue;
    const int x = static_cast<int>(px->x), y = static_cast<int>(px->y);
    const glm::vec3 seen = linear(with.mean(x, y, 1)), bare = linear(without.mean(x, y, 1));
    ++checked;
    if (saturation(seen) < 0.35f && glm::length(seen - bare) > 0.02f) ++grey;
    else ADD_FAILURE() << "smoke at (" << x << ", " << y << ") " << describe(seen) << " over " << describe(bare);
  }
  EXPECT_GE(checked, 2);
  EXPECT_GE(grey, checked * 3 / 4);
}

TEST_F(AnimPictures, BoostFlamesAreWarmAndThePipesOpen) {
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  const AnimSnapshot boost = idle_exhaust(1.5f, true);
  ASSERT_TRUE(boost.motor_on);
  EXPECT_GT(boost.pipes[0].profile.back(), 2.0f);  // the bell: mouth at r0 (1 + flare)
  EXPECT_NEAR(boost.pipes[0].profile.front(), 1.0f, 0.05f);
  int flames = 0;
  for (const AnimBillboard& b : boost.billboards) flames += b.glow > 0.0f;
  ASSERT_GT(flames, 5);
  const Camera cam = behind_the_house();
  AnimSnapshot no_particles = boost;
  no_particles.billboards.clear();
  const Picture with = draw_anim(renderer(), s, &boost, cam), without = draw_anim(renderer(), s, &no_particles, cam);
  int warm = 0, checked = 0;
  for (const AnimBillboard& b : boost.billboards) {
    if (b.glow == 0.0f || b.color.a < 0.3f) continue;
    const auto px = project_to_pixel(cam, kW, kH, b.position);
    if (!px || px->x < 2 || px->y < 2 || px->x > kW - 3 || px->y > kH - 3) continue;
    const glm::vec3 seen = linear(with.mean(static_cast<int>(px->x), static_cast<int>(px->y), 0));
    const glm::vec3 bare = linear(without.mean(static_cast<int>(px->x), static_cast<int>(px->y), 0));
    ++checked;
    // Warmer (redder against blue) and brighter than what is behind it.
    const bool ok = (seen.r - seen.b) - (bare.r - bare.b) > 0.1f && luminance(seen) > luminance(bare);
    warm += ok;
    if (!ok) std::cerr << "flame alpha " << b.color.a << " size " << b.size << ": " << describe(seen) << " over " << describe(bare) << "\n";
  }
  EXPECT_GT(checked, 3);
  EXPECT_GE(warm, checked * 3 / 4);
}

}  // namespace
}  // namespace lahaut::render
