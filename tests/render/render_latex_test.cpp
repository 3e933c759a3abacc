// The latex's light transmission (balloon_shading.glsl, Lighting::latex_transmission): a balloon
// between the camera and the sun glows brighter at its rim than without the term (the view there
// crosses more latex), about as bright at its centre (face on, the flat glow of before); a
// balloon lit from the front is the same picture with or without it. For the mesh balloons and
// the impostors alike.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 480, kH = 360;
const glm::vec3 kCentre{0.0f, 12.0f, 0.0f};
constexpr float kRadius = 1.0f;

RendererOptions level(bool impostor) {
  RendererOptions o;
  o.balloon_lod_pixels = impostor ? 1e9f : 0.0f;  // every balloon the detailed mesh, or an impostor
  o.balloon_impostor_pixels = impostor ? 1e9f : 0.0f;
  return o;
}

// One red balloon in the sky, seen level from 8 units; no house, no ground (their shadows and
// bounce stay out of it).
WorldSnapshot lone_balloon() {
  WorldSnapshot s = hand_made_snapshot({0.0f, -500.0f, 0.0f}, {kCentre}, {{0.86f, 0.08f, 0.10f}}, kRadius);
  s.string_points.clear();
  s.string_offsets.assign(1, 0);
  s.curtains.clear();
  return s;
}

Camera camera() {
  Camera c;
  c.target = kCentre;
  c.eye = kCentre + glm::vec3(0.0f, 0.0f, 8.0f);
  c.fov_y_deg = 30.0f;
  return c;
}

// Brightness: the largest linear channel (the one carrying a saturated balloon's hue; luminance
// would weigh a red balloon's green and blue, which the latex filters out).
float value(const glm::vec3& srgb) {
  const glm::vec3 c = linear(srgb);
  return std::max({c.r, c.g, c.b});
}

struct Glow {
  float centre = 0.0f, rim = 0.0f;  // value(): the middle fifth, and 80-92% out to the edge
};

// Along the rows through the big sphere's centre, out to both sides: where the balloon's pixels
// end (they part from the empty sky's), and the mean luminance at its centre and near its rim.
Glow measure(const Picture& pic, const Picture& sky) {
  const int cx = kW / 2, cy = kH / 2;
  Glow g;
  int n_centre = 0, n_rim = 0;
  for (int row = cy - 4; row <= cy + 4; ++row) {
    for (const int dir : {-1, 1}) {
      int edge = 0;
      for (int d = 0; d < kW / 2 - 1; ++d) {
        const glm::vec3 a = pic.at(cx + dir * d, row), b = sky.at(cx + dir * d, row);
        if (glm::length(a - b) < 0.02f) break;
        edge = d;
      }
      EXPECT_GT(edge, 40) << "the balloon spans too few pixels to measure";
      for (int d = 0; d <= edge; ++d) {
        const float l = value(pic.at(cx + dir * d, row));
        if (d < 0.2f * edge) g.centre += l, ++n_centre;
        if (d >= 0.8f * edge && d <= 0.92f * edge) g.rim += l, ++n_rim;
      }
    }
  }
  g.centre /= std::max(1, n_centre);
  g.rim /= std::max(1, n_rim);
  return g;
}

class Latex : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    LAHAUT_REQUIRE_DISPLAY();
    assets::set_warning_stream(nullptr);
    context();
    renderer_ = std::make_unique<SceneRenderer>(level(GetParam()));
    renderer_->set_parts({false, false, true});
  }
  // The picture with the sun towards `towards_sun`, the latex term at `latex`.
  Picture draw_lit(const WorldSnapshot& s, const glm::vec3& towards_sun, float latex) {
    renderer_->lighting().towards_sun = glm::normalize(towards_sun);
    renderer_->lighting().latex_transmission = latex;
    Picture p = draw(*renderer_, s, camera(), kW, kH);
    const FrameStats& st = renderer_->stats();
    EXPECT_EQ(GetParam() ? st.balloons_impostor : st.balloons_detailed, static_cast<int>(s.balloons.size()));
    return p;
  }
  std::unique_ptr<SceneRenderer> renderer_;
};

TEST_P(Latex, BackLitGlowsAtTheRim) {
  // The sun straight behind the balloon, a little above so it is not in the picture's middle.
  const glm::vec3 behind = kCentre - camera().eye + glm::vec3(0.0f, 1.0f, 0.0f);
  WorldSnapshot empty = lone_balloon();
  empty.balloons.clear();
  const Picture sky = draw_lit(empty, behind, 1.0f);
  const Glow with = measure(draw_lit(lone_balloon(), behind, 1.0f), sky);
  const Glow without = measure(draw_lit(lone_balloon(), behind, 0.0f), sky);
  std::printf("%s, back lit: centre %.4f -> %.4f, rim %.4f -> %.4f (without -> with the latex term)\n",
              GetParam() ? "impostor" : "mesh", without.centre, with.centre, without.rim, with.rim);
  // The red channel is near the tone map's shoulder (common.glsl) with or without: what shows is
  // a few percent more at the rim, and a rim that stands out of the face ten times as much.
  EXPECT_GT(with.rim, 1.04f * without.rim);
  EXPECT_GT(with.rim - with.centre, 4.0f * (without.rim - without.centre));  // the edge glows, not the face
}

TEST_P(Latex, FrontLitIsUnchanged) {
  // The sun behind the camera, a little above: no light comes through towards the eye.
  const glm::vec3 front = camera().eye - kCentre + glm::vec3(0.0f, 3.0f, 0.0f);
  const Picture with = draw_lit(lone_balloon(), front, 1.0f);
  const Picture without = draw_lit(lone_balloon(), front, 0.0f);
  int differ = 0;
  float worst = 0.0f;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float d = glm::length(with.at(x, y) - without.at(x, y));
      worst = std::max(worst, d);
      differ += d > 1.5f / 255.0f;
    }
  EXPECT_LE(worst, 2.0f / 255.0f);
  EXPECT_EQ(differ, 0);
}

INSTANTIATE_TEST_SUITE_P(Levels, Latex, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Impostor" : "Mesh"; });

}  // namespace
}  // namespace lahaut::render
