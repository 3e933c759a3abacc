// What the pictures show, checked at pixels found with the same camera matrices the renderer
// used: balloon colours where balloon centres project, blue sky above the horizon, darker
// ground in the shadows of the house and the canopy, curtains in the window, and a number of
// draw calls that does not grow with the balloons.
#include <gtest/gtest.h>

#include <limits>

#include "physics/custom/custom_backend.hpp"
#include "physics/scenes/scenes.hpp"
#include "render/balloon_batch.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 640, kH = 360;

class Pictures : public ::testing::Test {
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
  static Camera preset(const char* name, const WorldSnapshot& s) {
    return *camera_preset(name, s, static_cast<float>(kW) / kH);
  }
  static SceneRenderer* renderer_;
};
SceneRenderer* Pictures::renderer_ = nullptr;

// Does the ray from eye along d hit the sphere before distance t_max?
bool hits(const glm::vec3& eye, const glm::vec3& d, const glm::vec3& centre, float radius, float t_max) {
  const glm::vec3 oc = eye - centre;
  const float bq = glm::dot(oc, d), cq = glm::dot(oc, oc) - radius * radius;
  const float disc = bq * bq - cq;
  if (disc < 0.0f) return false;
  const float t = -bq - std::sqrt(disc);
  return t > 0.0f && t < t_max;
}

// Is the centre of balloon i the first thing the eye sees along its ray? Each other balloon
// is its two spheres (big at the centre, small below along the axis, with the knot), a little
// enlarged.
bool centre_visible(const WorldSnapshot& s, size_t i, const glm::vec3& eye) {
  const glm::vec3 c = s.balloons[i].position, d = glm::normalize(c - eye);
  const float t_front = glm::length(c - eye) - s.balloons[i].radius;
  for (size_t j = 0; j < s.balloons.size(); ++j) {
    if (j == i) continue;
    const BalloonView& b = s.balloons[j];
    const glm::vec3 axis = b.orientation * glm::vec3(0.0f, 1.0f, 0.0f);
    if (hits(eye, d, b.position, 1.15f * b.radius, t_front) ||
        hits(eye, d, b.position - axis * b.offset, 1.15f * b.small_radius + 0.1f * b.radius, t_front))
      return false;
  }
  return true;
}

// The most saturated pixel within `half` of (x, y): strings (pale, one pixel wide) may cross
// a balloon's centre.
glm::vec3 most_saturated(const Picture& pic, int x, int y, int half) {
  glm::vec3 best = linear(pic.at(x, y));
  for (int dy = -half; dy <= half; ++dy)
    for (int dx = -half; dx <= half; ++dx) {
      const glm::vec3 c = linear(pic.at(x + dx, y + dy));
      if (saturation(c) > saturation(best)) best = c;
    }
  return best;
}

struct HueCheck {
  int checked = 0, matched = 0;
  std::string misses;  // one line per balloon whose colour did not show
  float fraction() const { return checked > 0 ? static_cast<float>(matched) / checked : 0.0f; }
};

// Compares the hue at each visible saturated balloon's centre with its instance colour (both
// linear). search: 0 takes the 3x3 mean at the centre, n > 0 the most saturated pixel within n.
HueCheck balloon_hues(const WorldSnapshot& s, const Camera& cam, const Picture& pic, float max_degrees, int search = 0) {
  HueCheck r;
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    const BalloonView& b = s.balloons[i];
    if (saturation(b.color) < 0.5f || !centre_visible(s, i, cam.eye)) continue;
    const auto p = project_to_pixel(cam, pic.width, pic.height, b.position);
    if (!p || p->x < 2 || p->y < 2 || p->x > pic.width - 3 || p->y > pic.height - 3) continue;
    const int x = static_cast<int>(p->x), y = static_cast<int>(p->y);
    const glm::vec3 seen = search > 0 ? most_saturated(pic, x, y, search) : linear(pic.mean(x, y, 1));
    ++r.checked;
    const float dh = hue_distance(hue(seen), hue(b.color));
    if (dh <= max_degrees && saturation(seen) > 0.3f) {
      ++r.matched;
    } else {
      std::ostringstream o;
      o << "balloon " << i << " at pixel (" << x << ", " << y << "): colour " << describe(b.color) << ", seen "
        << describe(seen) << ", hue off by " << dh << " degrees\n";
      r.misses += o.str();
    }
  }
  return r;
}

TEST_F(Pictures, BalloonColoursShowWhereTheirCentresProject) {
  const glm::vec3 house{0.0f, 0.0f, 0.0f};
  const WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 6, 3, 1.1f, 7.0f), test_palette(), 0.4f);
  const Camera cam = preset("default", s);
  const Picture pic = draw(renderer(), s, cam, kW, kH);
  const HueCheck h = balloon_hues(s, cam, pic, 20.0f);
  EXPECT_EQ(h.matched, h.checked) << h.misses;
  EXPECT_GE(h.checked, 15);
}

TEST_F(Pictures, BalloonColoursShowInTheUpSceneAfterTwoSeconds) {
  const SceneSpec spec = up_scene();
  CustomBackend backend;
  backend.build(spec);
  for (int i = 0; i < 120; ++i) backend.step(spec.dt, Controls{});
  WorldSnapshot s;
  backend.snapshot(s);
  renderer().set_stage(stage_from_spec(spec));
  const Camera cam = preset("default", s);
  const Picture pic = draw(renderer(), s, cam, kW, kH);
  // Strings cross some centres and the analytic visibility test is only approximate (knots,
  // egg shapes): most, not all.
  const HueCheck h = balloon_hues(s, cam, pic, 30.0f, 2);
  EXPECT_GE(h.fraction(), 0.9f) << h.misses;
  EXPECT_GE(h.checked, 20) << "the saturated balloons whose centres nothing hides";
  renderer().set_stage({});
}

TEST_F(Pictures, SkyAboveTheHorizonIsBlue) {
  const glm::vec3 house{0.0f};
  const WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 3, 2, 1.0f, 7.0f), test_palette());
  // Looking up from the lawn: all sky.
  Camera up;
  up.eye = {0.0f, 1.5f, 40.0f};
  up.target = {0.0f, 40.0f, 0.0f};
  const Picture sky = draw(renderer(), s, up, kW, kH);
  for (int y = 5; y < kH / 2; y += 40)
    for (int x = 5; x < kW; x += 60) {
      const glm::vec3 c = sky.at(x, y);
      EXPECT_GT(c.b, c.r) << "at (" << x << ", " << y << "): " << describe(c);
    }
  // The default view's top corners, above the canopy.
  const Picture pic = draw(renderer(), s, preset("default", s), kW, kH);
  for (int x : {8, kW - 8}) {
    const glm::vec3 c = pic.mean(x, 8, 3);
    EXPECT_GT(c.b, c.r) << describe(c);
  }
}

TEST_F(Pictures, TheHouseAndTheCanopyShadowTheGround) {
  const glm::vec3 towards_sun = glm::normalize(renderer().lighting().towards_sun);
  // Casters in the air; where their centres' shadows fall on the ground.
  const glm::vec3 house{0.0f, 4.0f, 0.0f};
  const glm::vec3 house_centre = house + glm::vec3(0.0f, 1.2f, 0.0f);
  const auto on_ground = [&](const glm::vec3& p) { return p - towards_sun * (p.y / towards_sun.y); };
  std::vector<glm::vec3> grid = balloon_grid(house, 6, 4, 0.5f, 8.0f);
  WorldSnapshot lifted = hand_made_snapshot(house, grid, test_palette(), 0.3f);
  glm::vec3 canopy_centre(0.0f);
  for (const glm::vec3& g : grid) canopy_centre += g / static_cast<float>(grid.size());
  const glm::vec3 house_shadow = on_ground(house_centre), canopy_shadow = on_ground(canopy_centre);
  // The same ground with the casters far away.
  WorldSnapshot away = lifted;
  away.house_position += glm::vec3(300.0f, 0.0f, 0.0f);
  for (auto& b : away.balloons) b.position += glm::vec3(300.0f, 0.0f, 0.0f);
  for (auto& p : away.string_points) p += glm::vec3(300.0f, 0.0f, 0.0f);
  for (auto& c : away.curtains)
    for (auto& p : c.points) p += glm::vec3(300.0f, 0.0f, 0.0f);

  for (const glm::vec3& spot : {house_shadow, canopy_shadow}) {
    // Straight down onto the spot from high above: the casters project away from it.
    Camera cam;
    cam.eye = spot + glm::vec3(0.0f, 40.0f, 0.01f);
    cam.target = spot;
    const Picture shaded = draw(renderer(), lifted, cam, kW, kH);
    const Picture lit = draw(renderer(), away, cam, kW, kH);
    const float in_shadow = luminance(linear(shaded.mean(kW / 2, kH / 2, 2)));
    const float in_sun = luminance(linear(lit.mean(kW / 2, kH / 2, 2)));
    EXPECT_LT(in_shadow, 0.6f * in_sun) << "spot (" << spot.x << ", " << spot.z << ")";
    // And in the same picture, lawn on the sun's side of the house is lit.
    const glm::vec3 sunny = house_shadow + glm::normalize(glm::vec3(towards_sun.x, 0.0f, towards_sun.z)) * 14.0f;
    const auto px = project_to_pixel(cam, kW, kH, sunny);
    if (px && px->x > 3 && px->y > 3 && px->x < kW - 4 && px->y < kH - 4) {
      EXPECT_LT(in_shadow, 0.6f * luminance(linear(shaded.mean(static_cast<int>(px->x), static_cast<int>(px->y), 2))));
    }
  }
}

TEST_F(Pictures, CurtainsShowThroughTheWindow) {
  const glm::vec3 house{0.0f};
  WorldSnapshot with = hand_made_snapshot(house, {}, test_palette());
  WorldSnapshot without = with;
  without.curtains.clear();
  Camera cam;
  cam.eye = {-1.1f, 1.5f, 8.0f};
  cam.target = {-1.1f, 1.5f, 0.0f};
  cam.fov_y_deg = 25.0f;
  const Picture a = draw(renderer(), with, cam, kW, kH), b = draw(renderer(), without, cam, kW, kH);
  // A pane of the left window (its centre is a glazing bar).
  const auto p = project_to_pixel(cam, kW, kH, {-1.3f, 1.72f, 1.42f});
  ASSERT_TRUE(p);
  const glm::vec3 ca = a.mean(static_cast<int>(p->x), static_cast<int>(p->y), 2);
  const glm::vec3 cb = b.mean(static_cast<int>(p->x), static_cast<int>(p->y), 2);
  EXPECT_GT(glm::length(ca - cb), 0.05f) << describe(ca) << " vs " << describe(cb);
  EXPECT_GT(ca.r, ca.b);  // the cloth is warm
}

TEST_F(Pictures, APipeProfileWidensThatPipe) {
  const WorldSnapshot s = hand_made_snapshot({0.0f, 0.0f, 0.0f}, {}, test_palette());
  // From the right, level with the right-hand pipe (house frame (0.9, 0.4, -1.5), along -z).
  Camera cam;
  cam.eye = {6.0f, 0.4f, -1.7f};
  cam.target = {0.9f, 0.4f, -1.7f};
  cam.fov_y_deg = 12.0f;
  const auto above = project_to_pixel(cam, kW, kH, {0.9f, 0.4f + 0.15f, -1.7f});
  ASSERT_TRUE(above);
  const Picture thin = draw(renderer(), s, cam, kW, kH);
  PipeProfile wide;
  wide.fill(4.0f);  // radius 0.06 -> 0.24
  renderer().set_pipe_profile(1, wide);
  const Picture fat = draw(renderer(), s, cam, kW, kH);
  PipeProfile one;
  one.fill(1.0f);
  renderer().set_pipe_profile(1, one);
  const int x = static_cast<int>(above->x), y = static_cast<int>(above->y);
  EXPECT_GT(glm::length(thin.mean(x, y, 1) - fat.mean(x, y, 1)), 0.1f)
      << describe(thin.mean(x, y, 1)) << " vs " << describe(fat.mean(x, y, 1));
}

TEST_F(Pictures, DrawCallsDoNotGrowWithTheBalloons) {
  const glm::vec3 house{0.0f};
  const WorldSnapshot ten = hand_made_snapshot(house, balloon_grid(house, 5, 2, 0.8f, 7.0f), test_palette());
  const WorldSnapshot thousand = hand_made_snapshot(house, balloon_grid(house, 40, 25, 0.5f, 7.0f), test_palette(), 0.2f);
  draw(renderer(), ten, preset("default", ten), kW, kH);
  const FrameStats a = renderer().stats();
  draw(renderer(), thousand, preset("default", thousand), kW, kH);
  const FrameStats b = renderer().stats();
  EXPECT_EQ(a.balloons_drawn, 10);
  EXPECT_EQ(b.balloons_drawn, 1000);
  EXPECT_EQ(a.draw_calls, b.draw_calls);
  EXPECT_EQ(a.shadow_draw_calls, b.shadow_draw_calls);
  EXPECT_GT(b.triangles, a.triangles);
  EXPECT_LT(a.draw_calls, 64);
  // Close up, the same: detailed and low meshes are two draws whatever the mix.
  Camera near = preset("default", ten);
  near.eye = glm::mix(near.target, near.eye, 0.12f);
  draw(renderer(), ten, near, kW, kH);
  EXPECT_GT(renderer().stats().balloons_detailed, 0);
  EXPECT_EQ(renderer().stats().draw_calls, a.draw_calls);
}

TEST_F(Pictures, NonFiniteBalloonsAreSkippedNotDrawn) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec3 house{0.0f};
  WorldSnapshot s = hand_made_snapshot(house, balloon_grid(house, 4, 2, 1.0f, 7.0f), test_palette());
  s.balloons[0].position = glm::vec3(nan);
  s.balloons[1].radius = nan;
  s.string_points[0] = glm::vec3(nan);
  s.curtains[0].points[8] = glm::vec3(nan);
  const Picture pic = draw(renderer(), s, preset("default", s), kW, kH);
  EXPECT_EQ(renderer().stats().balloons_skipped, 2);
  EXPECT_EQ(renderer().stats().balloons_drawn, 6);
  // The picture is still a picture: sky at the top.
  const glm::vec3 c = pic.mean(8, 8, 3);
  EXPECT_GT(c.b, c.r);
}

}  // namespace
}  // namespace lahaut::render
