// The scaled view (render/scaled_view.hpp): a scene drawn at half the pixels and stretched over
// its viewport looks like the scene drawn at full size, block by block (the same colours where
// they are, only softer), fills exactly its viewport of a bigger (multisampled) framebuffer and
// leaves the rest of it alone, and follows a change of size.
#include <gtest/gtest.h>

#include "render/scaled_view.hpp"
#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 480, kH = 270;

class Scaled : public ::testing::Test {
 protected:
  void SetUp() override { LAHAUT_REQUIRE_DISPLAY(); context(); }
};

WorldSnapshot scene() {
  const glm::vec3 house{0.0f};
  return hand_made_snapshot(house, balloon_grid(house, 5, 3, 1.2f, 7.0f), test_palette(), 0.5f);
}

// Draws `s` at `scale` of the viewport `dst` of a kW x kH multisampled target cleared to magenta.
Picture draw_scaled(SceneRenderer& r, ScaledView& view, const WorldSnapshot& s, const Camera& cam, float scale,
                    const Viewport& dst) {
  OffscreenTarget target(kW, kH, 4);
  target.bind();
  glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Viewport low = view.begin(static_cast<int>(dst.width * scale), static_cast<int>(dst.height * scale), 4);
  EXPECT_EQ(low.width, static_cast<int>(dst.width * scale));
  r.draw(s, cam, low);
  view.end(target.fbo(), dst);
  return {kW, kH, target.read_rgb()};
}

TEST_F(Scaled, HalfThePixelsLooksLikeTheFullPictureBlockByBlock) {
  SceneRenderer r;
  ScaledView view;
  const WorldSnapshot s = scene();
  const Camera cam = *camera_preset("default", s, static_cast<float>(kW) / kH);
  const Picture full = draw(r, s, cam, kW, kH);
  const Picture half = draw_scaled(r, view, s, cam, 0.5f, {0, 0, kW, kH});
  // 16 x 16 blocks: the mean colours agree (an edge softened by the stretch moves a block's
  // mean a little, a misplaced or missing picture a lot).
  float worst = 0.0f;
  for (int y = 8; y < kH; y += 16)
    for (int x = 8; x < kW; x += 16) {
      const glm::vec3 d = glm::abs(full.mean(x, y, 7) - half.mean(x, y, 7));
      worst = std::max(worst, std::max(d.r, std::max(d.g, d.b)));
    }
  EXPECT_LT(worst, 0.12f);
  // No magenta anywhere: the stretched picture covers the whole viewport.
  for (int y = 0; y < kH; y += 5)
    for (int x = 0; x < kW; x += 5) {
      const glm::vec3 c = half.at(x, y);
      ASSERT_FALSE(c.r > 0.9f && c.g < 0.1f && c.b > 0.9f) << "uncovered at " << x << "," << y;
    }
}

TEST_F(Scaled, FillsItsViewportOnlyAndFollowsASizeChange) {
  SceneRenderer r;
  ScaledView view;
  const WorldSnapshot s = scene();
  const Viewport dst{120, 40, kW - 120, kH - 40};  // a side panel's width and a status bar left out
  const Camera cam = *camera_preset("default", s, static_cast<float>(dst.width) / dst.height);
  for (float scale : {0.5f, 0.25f}) {
    const Picture pic = draw_scaled(r, view, s, cam, scale, dst);
    // Rows count from the top: the viewport's bottom 40 rows of GL are the picture's last 40.
    const glm::vec3 panel = pic.at(60, kH / 2), bar = pic.at(kW / 2, kH - 20), inside = pic.at(kW / 2, 60);
    EXPECT_NEAR(panel.r, 1.0f, 0.02f);
    EXPECT_NEAR(panel.g, 0.0f, 0.02f);
    EXPECT_NEAR(bar.g, 0.0f, 0.02f);
    EXPECT_GT(inside.g, 0.2f) << "scale " << scale;  // the sky, not magenta
  }
}

}  // namespace
}  // namespace lahaut::render
