// The third level of detail: far balloons as impostors (camera-facing quads ray-cast as the
// balloon's egg in impostor.frag). Their pixels carry the balloon hues where the balloons project
// and leave the sky elsewhere; a balloon drawn as a mesh and as an impostor looks the same (mean
// colour, area); the written depth hides the right one where a mesh and an impostor overlap;
// the draw calls do not grow from 1,000 to 10,000 balloons; far strings are thinned.
#include <gtest/gtest.h>

#include "render/balloon_lod.hpp"
#include "render/string_lod.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 640, kH = 360;

RendererOptions with_lod(float mesh_pixels, float impostor_pixels) {
  RendererOptions o;
  o.balloon_lod_pixels = mesh_pixels;
  o.balloon_impostor_pixels = impostor_pixels;
  return o;
}

class Impostors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have_display()) return;
    assets::set_warning_stream(nullptr);
    context();
    meshes_ = new SceneRenderer(with_lod(0.0f, 0.0f));        // every balloon the detailed mesh
    impostors_ = new SceneRenderer(with_lod(1e9f, 1e9f));     // every balloon an impostor
    standard_ = new SceneRenderer();                          // the sandbox's thresholds
  }
  static void TearDownTestSuite() {
    delete meshes_;
    delete impostors_;
    delete standard_;
  }
  void SetUp() override { LAHAUT_REQUIRE_DISPLAY(); }
  static SceneRenderer *meshes_, *impostors_, *standard_;
};
SceneRenderer* Impostors::meshes_ = nullptr;
SceneRenderer* Impostors::impostors_ = nullptr;
SceneRenderer* Impostors::standard_ = nullptr;

// A lone balloon (no house in view, no strings), seen from the side at `distance`.
WorldSnapshot lone_balloon(const glm::vec3& centre, const glm::vec3& colour, float radius) {
  WorldSnapshot s = hand_made_snapshot({0.0f, -500.0f, 0.0f}, {centre}, {colour}, radius);
  s.string_points.clear();
  s.string_offsets.assign(1, 0);
  s.curtains.clear();
  return s;
}

Camera looking_at(const glm::vec3& target, float distance) {
  Camera c;
  c.target = target;
  c.eye = target + glm::vec3(0.0f, 0.0f, distance);
  c.fov_y_deg = 30.0f;
  return c;
}

TEST(BalloonLod, ThreeLevelsBySize) {
  const LodThresholds t{40.0f, 12.0f};
  EXPECT_EQ(balloon_level(41.0f, t), BalloonLevel::kMesh);
  EXPECT_EQ(balloon_level(40.0f, t), BalloonLevel::kLowMesh);
  EXPECT_EQ(balloon_level(12.5f, t), BalloonLevel::kLowMesh);
  EXPECT_EQ(balloon_level(12.0f, t), BalloonLevel::kImpostor);
  // A radius of 1 at distance 10 with a 90 degree field of view over 720 rows: 36 pixels.
  EXPECT_NEAR(projected_pixels(1.0f, 10.0f, pixels_per_unit(720, 90.0f)), 36.0f, 1e-3f);
}

TEST_F(Impostors, FarBalloonsShowTheirHuesAndTheSkyShowsElsewhere) {
  const glm::vec3 house{0.0f};
  const WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 6, 3, 1.1f, 7.0f), test_palette(), 0.4f);
  Camera cam = *camera_preset("default", s, static_cast<float>(kW) / kH);
  const Picture pic = draw(*impostors_, s, cam, kW, kH);
  ASSERT_EQ(impostors_->stats().balloons_impostor, 18);
  int matched = 0;
  for (const BalloonView& b : s.balloons) {
    const auto p = project_to_pixel(cam, kW, kH, b.position);
    ASSERT_TRUE(p);
    const glm::vec3 seen = linear(pic.mean(static_cast<int>(p->x), static_cast<int>(p->y), 1));
    if (hue_distance(hue(seen), hue(b.color)) <= 20.0f && saturation(seen) > 0.3f) ++matched;
    else ADD_FAILURE() << "balloon " << describe(b.color) << " seen " << describe(seen);
  }
  EXPECT_EQ(matched, 18);
  // Between and above the balloons: sky (blue over red), not quads.
  for (const glm::vec3 off : {glm::vec3(0.0f, 4.0f, 0.0f), glm::vec3(-5.0f, 9.0f, 0.0f), glm::vec3(5.0f, 9.0f, 0.0f)}) {
    const auto p = project_to_pixel(cam, kW, kH, house + glm::vec3(0.0f, 7.0f, 0.0f) + off);
    ASSERT_TRUE(p);
    const glm::vec3 c = pic.mean(static_cast<int>(p->x), static_cast<int>(p->y), 1);
    EXPECT_GT(c.b, c.r) << "at " << describe(off) << ": " << describe(c);
  }
}

// The balloon's pixels (those that differ from the empty sky) and their mean colour.
struct Blob {
  int pixels = 0;
  glm::vec3 mean{0.0f};
};
Blob blob(const Picture& pic, const Picture& empty) {
  Blob b;
  for (int y = 0; y < pic.height; ++y)
    for (int x = 0; x < pic.width; ++x)
      if (glm::length(pic.at(x, y) - empty.at(x, y)) > 0.08f) {
        ++b.pixels;
        b.mean += linear(pic.at(x, y));
      }
  if (b.pixels > 0) b.mean /= static_cast<float>(b.pixels);
  return b;
}

TEST_F(Impostors, AMeshAndAnImpostorOfTheSameBalloonLookAlike) {
  for (const glm::vec3& colour : {glm::vec3(0.86f, 0.08f, 0.10f), glm::vec3(0.10f, 0.70f, 0.15f)}) {
    const glm::vec3 centre{0.0f, 20.0f, 0.0f};
    const WorldSnapshot s = lone_balloon(centre, colour, 1.0f);
    WorldSnapshot none = s;
    none.balloons.clear();
    const Camera cam = looking_at(centre + glm::vec3(0.0f, -0.2f, 0.0f), 14.0f);  // ~25 pixels of radius
    const Picture empty = draw(*meshes_, none, cam, kW, kH);
    const Blob mesh = blob(draw(*meshes_, s, cam, kW, kH), empty);
    EXPECT_EQ(meshes_->stats().balloons_detailed, 1);
    const Blob imp = blob(draw(*impostors_, s, cam, kW, kH), empty);
    EXPECT_EQ(impostors_->stats().balloons_impostor, 1);
    ASSERT_GT(mesh.pixels, 500);
    // The same egg (the impostor has no knot: a few pixels fewer).
    EXPECT_NEAR(static_cast<float>(imp.pixels) / mesh.pixels, 1.0f, 0.06f) << imp.pixels << " vs " << mesh.pixels;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(imp.mean[k], mesh.mean[k], 0.03f) << describe(imp.mean) << " vs " << describe(mesh.mean);
  }
}

TEST_F(Impostors, DepthHidesTheFartherOfAMeshAndAnImpostor) {
  // Small near balloons become impostors, big far ones meshes (standard thresholds); each pair
  // lies on one line of sight, and the near one must show whatever its level.
  const glm::vec3 eye{0.0f, 10.0f, 40.0f};
  const glm::vec3 red{0.86f, 0.08f, 0.10f}, blue{0.08f, 0.25f, 0.85f};
  for (bool impostor_in_front : {true, false}) {
    const glm::vec3 near_c = eye + glm::vec3(0.0f, 0.0f, -15.0f), far_c = eye + glm::vec3(0.0f, 0.0f, -35.0f);
    // 360 rows at 30 degrees: 672 pixels per unit at distance 1. In front 0.25 at 15 (11 pixels:
    // an impostor) before 3 at 35 (58: the mesh); or 1.5 at 15 (67: the mesh) before 0.5 at 35 (10).
    const float near_r = impostor_in_front ? 0.25f : 1.5f, far_r = impostor_in_front ? 3.0f : 0.5f;
    WorldSnapshot s = lone_balloon(near_c, red, near_r);
    s.balloons.push_back(lone_balloon(far_c, blue, far_r).balloons[0]);
    Camera cam;
    cam.eye = eye;
    cam.target = eye + glm::vec3(0.0f, 0.0f, -1.0f);
    cam.fov_y_deg = 30.0f;
    const Picture pic = draw(*standard_, s, cam, kW, kH);
    const FrameStats& st = standard_->stats();
    EXPECT_EQ(st.balloons_impostor, 1);
    EXPECT_EQ(st.balloons_detailed, 1);
    const glm::vec3 c = linear(pic.mean(kW / 2, kH / 2, 1));
    EXPECT_LT(hue_distance(hue(c), hue(red)), 20.0f) << (impostor_in_front ? "impostor" : "mesh") << " in front, seen "
                                                     << describe(c);
  }
}

TEST_F(Impostors, DrawCallsAreTheSameFor1000And10000Balloons) {
  const glm::vec3 house{0.0f};
  const WorldSnapshot thousand =
      hand_made_snapshot(house, balloon_grid(house, 40, 25, 0.5f, 7.0f), test_palette(), 0.2f);
  const WorldSnapshot ten_thousand =
      hand_made_snapshot(house, balloon_grid(house, 125, 80, 0.3f, 7.0f), test_palette(), 0.12f);
  const Camera cam = *camera_preset("default", ten_thousand, static_cast<float>(kW) / kH);
  draw(*standard_, thousand, cam, kW, kH);
  const FrameStats a = standard_->stats();
  draw(*standard_, ten_thousand, cam, kW, kH);
  const FrameStats b = standard_->stats();
  EXPECT_EQ(a.balloons_drawn, 1000);
  EXPECT_EQ(b.balloons_drawn, 10000);
  EXPECT_GT(b.balloons_impostor, 9000);
  EXPECT_EQ(a.draw_calls, b.draw_calls);
  EXPECT_EQ(a.shadow_draw_calls, b.shadow_draw_calls);
  // Close up, all three levels at once: still the same number.
  Camera near = cam;
  near.eye = glm::mix(near.target, near.eye, 0.015f);
  draw(*standard_, ten_thousand, near, kW, kH);
  const FrameStats c = standard_->stats();
  EXPECT_GT(c.balloons_detailed, 0);
  EXPECT_GT(c.balloons_impostor, 0);
  EXPECT_LT(c.balloons_detailed + c.balloons_impostor, c.balloons_drawn) << "some on the low mesh";
  EXPECT_EQ(c.draw_calls, a.draw_calls);
}

TEST(StringLod, FarStringsAreKeptOneInNNearOnesAll) {
  const glm::vec3 house{0.0f};
  WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 10, 1, 1.0f, 7.0f), test_palette(), 0.3f);
  WorldSnapshot out;
  const float ppu = pixels_per_unit(720, 45.0f);  // 869 pixels per unit at distance 1
  // From 10 units a 0.3 balloon is 26 pixels: near, all kept.
  EXPECT_EQ(thin_far_strings(s, {0.0f, 7.0f, 10.0f}, ppu, {12.0f, 4}, out), 0);
  EXPECT_EQ(out.string_offsets.size(), 11u);
  // From 100 units, 2.6 pixels: far, strings 0, 4 and 8 kept.
  EXPECT_EQ(thin_far_strings(s, {0.0f, 7.0f, 100.0f}, ppu, {12.0f, 4}, out), 7);
  ASSERT_EQ(out.string_offsets.size(), 4u);
  EXPECT_EQ(out.string_points[2], s.string_points[8]);
  EXPECT_EQ(thin_far_strings(s, {0.0f, 7.0f, 100.0f}, ppu, {12.0f, 1}, out), 0);
}

}  // namespace
}  // namespace lahaut::render
