// Occlusion culling in the renderer (render/occlusion_culler.hpp through BalloonBatch and
// StringBatch): a dense canopy drawn with and without it gives the same picture, pixel for
// pixel, near (mesh levels) and far (impostors), while most of the canopy's balloons are left
// out of the colour pass, many out of the shadow pass, and the strings inside it are dropped.
#include <gtest/gtest.h>

#include <random>

#include "render_test_support.hpp"

namespace lahaut::render {
namespace {

using namespace testing;

constexpr int kW = 640, kH = 360;

// A canopy of nx * ny * nz balloons of radius r, jittered on a body-centred lattice around
// centre: pressed together like the film's.
std::vector<glm::vec3> canopy(int nx, int ny, int nz, float r, const glm::vec3& centre) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> jitter(-0.1f * r, 0.1f * r);
  std::vector<glm::vec3> out;
  const float step = 1.8f * r;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const float shift = 0.5f * static_cast<float>(k % 2);
        out.push_back(centre + step * glm::vec3(i - 0.5f * (nx - 1) + shift, 1.2f * (j - 0.5f * (ny - 1) + shift),
                                                0.75f * (k - 0.5f * (nz - 1))) +
                      glm::vec3(jitter(rng), jitter(rng), jitter(rng)));
      }
  return out;
}

// hand_made_snapshot's strings, each cut into 8 segments (as a simulated string is): the ones
// ending inside the canopy run their last segments behind its front balloons.
WorldSnapshot with_canopy(const glm::vec3& house, const std::vector<glm::vec3>& centres) {
  WorldSnapshot s = hand_made_snapshot(house, centres, test_palette(), 0.4f);
  std::vector<glm::vec3> points;
  std::vector<uint32_t> offsets{0};
  for (size_t i = 0; i + 1 < s.string_offsets.size(); ++i) {
    const glm::vec3 a = s.string_points[s.string_offsets[i]], b = s.string_points[s.string_offsets[i + 1] - 1];
    for (int k = 0; k <= 8; ++k) points.push_back(glm::mix(a, b, k / 8.0f));
    offsets.push_back(static_cast<uint32_t>(points.size()));
  }
  s.string_points = points;
  s.string_offsets = offsets;
  return s;
}

RendererOptions culling(bool on) {
  RendererOptions o;
  o.occlusion_culling = on;
  return o;
}

class Culling : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have_display()) return;
    assets::set_warning_stream(nullptr);
    context();
    on_ = new SceneRenderer(culling(true));
    off_ = new SceneRenderer(culling(false));
  }
  static void TearDownTestSuite() {
    delete on_;
    delete off_;
  }
  void SetUp() override { LAHAUT_REQUIRE_DISPLAY(); }
  static SceneRenderer *on_, *off_;
};
SceneRenderer* Culling::on_ = nullptr;
SceneRenderer* Culling::off_ = nullptr;

int differing_pixels(const Picture& a, const Picture& b) {
  int n = 0;
  for (size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    n += (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2]) ? 1 : 0;
  return n;
}

void expect_same_picture_fewer_balloons(SceneRenderer& on, SceneRenderer& off, const WorldSnapshot& s,
                                        const Camera& cam, double min_culled_fraction) {
  const Picture with = draw(on, s, cam, kW, kH);
  const FrameStats st = on.stats();
  const Picture without = draw(off, s, cam, kW, kH);
  EXPECT_EQ(differing_pixels(with, without), 0);
  EXPECT_EQ(off.stats().balloons_culled, 0);
  EXPECT_EQ(off.stats().string_segments_culled, 0);
  const double n = static_cast<double>(s.balloons.size());
  EXPECT_GT(st.balloons_culled, min_culled_fraction * n) << "of " << n;
  EXPECT_GT(st.shadow_balloons_culled, min_culled_fraction * n) << "of " << n;
  EXPECT_GT(st.string_segments_culled, 0);
  // Culling leaves the draw calls alone: every level is still issued.
  EXPECT_EQ(st.draw_calls, off.stats().draw_calls);
}

TEST_F(Culling, FarCanopyOfImpostorsLooksTheSameWithMuchLeftOut) {
  const WorldSnapshot s = with_canopy({0, 0, 0}, canopy(22, 12, 12, 0.4f, {0, 16, 0}));
  const Camera cam = *camera_preset("default", s, static_cast<float>(kW) / kH);
  expect_same_picture_fewer_balloons(*on_, *off_, s, cam, 0.4);  // 45% when written
  EXPECT_GT(on_->stats().balloons_impostor, 0);
}

TEST_F(Culling, NearCanopyOfMeshesLooksTheSame) {
  const WorldSnapshot s = with_canopy({0, 0, 0}, canopy(10, 6, 8, 0.4f, {0, 8, 0}));
  Camera cam;
  cam.target = {0.0f, 8.0f, 0.0f};
  cam.eye = {2.0f, 9.0f, 9.0f};
  cam.fov_y_deg = 40.0f;
  expect_same_picture_fewer_balloons(*on_, *off_, s, cam, 0.3);
  const FrameStats& st = on_->stats();
  EXPECT_GT(st.balloons_drawn - st.balloons_impostor, 0);  // mesh levels in view
}

TEST_F(Culling, AUserBalloonMeshIsNotCulled) {
  // The culler's spheres fit the built-in balloon only.
  RendererOptions o;
  o.balloon_mesh = LAHAUT_ASSET_DIR "/meshes/balloon_low.obj";
  SceneRenderer user(o);
  const WorldSnapshot s = with_canopy({0, 0, 0}, canopy(8, 4, 6, 0.4f, {0, 12, 0}));
  draw(user, s, *camera_preset("default", s, static_cast<float>(kW) / kH), kW, kH);
  EXPECT_EQ(user.stats().balloons_culled, 0);
  EXPECT_EQ(user.stats().shadow_balloons_culled, 0);
}

}  // namespace
}  // namespace lahaut::render
