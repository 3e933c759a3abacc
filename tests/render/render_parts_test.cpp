// SceneRenderer::set_parts (the sandbox's house / ground / sky toggles, `lahaut render --hide`):
// each hidden part leaves the picture, and only it. A hidden sky leaves the plain fog colour the
// viewport is cleared to; a hidden ground shows what is behind it; a hidden house takes its
// shadow along.
#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 320, kH = 180;

// Distinct colours in rows [y0, y1) of the picture's left third (clear of the canopy).
size_t colours(const Picture& p, int y0, int y1) {
  std::set<uint32_t> seen;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < p.width / 3; ++x) {
      const uint8_t* c = &p.rgb[(static_cast<size_t>(y) * p.width + x) * 3];
      seen.insert(c[0] << 16 | c[1] << 8 | c[2]);
    }
  return seen.size();
}

int differing(const Picture& a, const Picture& b, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < a.width; ++x) n += glm::length(a.at(x, y) - b.at(x, y)) > 0.0f ? 1 : 0;
  return n;
}

class Parts : public ::testing::Test {
 protected:
  void SetUp() override {
    LAHAUT_REQUIRE_DISPLAY();
    assets::set_warning_stream(nullptr);
    context();
    snapshot_ = hand_made_snapshot({0, 0, 0}, balloon_grid({0, 0, 0}, 4, 3, 0.9f, 7.0f), test_palette(), 0.4f);
    camera_ = *camera_preset("default", snapshot_, static_cast<float>(kW) / kH);
    renderer_ = std::make_unique<SceneRenderer>();
  }
  Picture with(const SceneParts& parts) {
    renderer_->set_parts(parts);
    Picture p = draw(*renderer_, snapshot_, camera_, kW, kH);
    stats_ = renderer_->stats();
    return p;
  }
  std::unique_ptr<SceneRenderer> renderer_;  // made once the context is
  WorldSnapshot snapshot_;
  Camera camera_;
  FrameStats stats_;
};

TEST_F(Parts, AHiddenSkyLeavesOnePlainColourAboveTheScene) {
  const Picture sky = with({});
  const Picture none = with({true, true, false});
  EXPECT_GT(colours(sky, 0, kH / 4), 20u) << "the sky box: a gradient and clouds";
  EXPECT_EQ(colours(none, 0, kH / 4), 1u) << "the fog colour the viewport is cleared to";
  EXPECT_EQ(differing(sky, none, kH * 9 / 10, kH), 0) << "the lawn in front is the same";
}

TEST_F(Parts, AHiddenGroundShowsTheSkyBelowTheHorizon) {
  const Picture ground = with({});
  const Picture none = with({true, false, true});
  const glm::vec3 lawn = linear(ground.mean(kW / 10, kH - 6, 4)), below = linear(none.mean(kW / 10, kH - 6, 4));
  EXPECT_GT(lawn.g, lawn.b) << describe(lawn);
  EXPECT_GT(below.b, below.g) << describe(below) << ": sky, not lawn";
  EXPECT_EQ(differing(ground, none, 0, kH / 10), 0) << "the sky above is the same";
}

TEST_F(Parts, AHiddenHouseTakesItsShadowAndItsDrawCalls) {
  const Picture house = with({});
  const int calls = stats_.draw_calls, shadow_calls = stats_.shadow_draw_calls;
  const Picture none = with({false, true, true});
  EXPECT_LT(stats_.draw_calls, calls);
  EXPECT_LT(stats_.shadow_draw_calls, shadow_calls);
  EXPECT_GT(differing(house, none, kH / 2, kH), kW * kH / 50) << "the house stood in the lower half";
  EXPECT_EQ(differing(house, none, 0, kH / 10), 0) << "the sky above is the same";
}

}  // namespace
}  // namespace lahaut::render
