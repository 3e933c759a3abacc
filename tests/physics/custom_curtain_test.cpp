// The custom solver's curtains: the top row rides the rod wherever the house goes, a curtain at
// rest hangs with bounded stretch, and wind blows it the way the wind goes, by the expected angle.
#include <gtest/gtest.h>

#include <cmath>

#include "custom/custom_backend.hpp"
#include "physics/test_util.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

double max_strain(const custom::CurtainSet& c, int curtain, int kind) {
  double worst = 0.0;
  const Vec3* p = c.points(curtain);
  for (const auto& s : c.springs(curtain))
    if (s.kind == kind) worst = std::max(worst, glm::length(p[s.j] - p[s.i]) / s.rest - 1.0);
  return worst;
}

TEST(CustomCurtain, TopRowStaysOnTheRodAsTheHouseMoves) {
  SceneSpec s = seed_scene();
  s.balloons.count = 10;  // the house climbs ...
  CustomBackend b;
  b.build(s);
  const auto& c = b.curtains();
  ASSERT_EQ(c.count(), 2);
  double moved = 0.0;
  const Vec3 start = b.house().p;
  test::run_for(b, 15.0, s.dt, test::thrust({1.2, 0.0, -0.8}),
                [&](const Backend&) {  // ... and sails
                  moved = glm::length(b.house().p - start);
                  for (int k = 0; k < 2; ++k)
                    for (int col = 0; col < c.cols(); ++col) {
                      const Vec3 pin =
                          b.house().p + s.curtains.rods[k] +
                          Vec3{(double(col) / (c.cols() - 1) - 0.5) * s.curtains.width, 0.0, 0.0};
                      ASSERT_NEAR(glm::length(c.points(k)[col] - pin), 0.0, 1e-9);
                    }
                });
  EXPECT_GT(moved, 5.0);
  // The rest of the cloth came along (it hangs below its rod, not left behind).
  for (int k = 0; k < 2; ++k) {
    const Vec3 bottom = c.points(k)[c.per_curtain() - c.cols() / 2];
    EXPECT_LT(glm::length(bottom - (b.house().p + s.curtains.rods[k])), 1.5 * s.curtains.height);
  }
}

TEST(CustomCurtain, AtRestItHangsStraightWithBoundedStretch) {
  SceneSpec s = curtain_scene();
  s.air.wind = Vec3{0.0};
  CustomBackend b;
  b.build(s);
  test::run_for(b, 8.0, s.dt);
  const auto& c = b.curtains();
  double speed = 0.0;
  for (const Vec3& v : c.v) speed = std::max(speed, glm::length(v));
  EXPECT_LT(speed, 1e-3);
  // Bound: the top vertical spring holding a whole column alone, (rows - 1) m g / (k L).
  const double rest = s.curtains.height / (s.curtains.rows - 1);
  const double bound = (s.curtains.rows - 1) * s.curtains.particle_mass * s.curtains.gravity /
                       (s.curtains.stiffness * rest);
  const double structural = max_strain(c, 0, 0);
  EXPECT_GT(structural, 0.0);
  EXPECT_LT(structural, bound);
  EXPECT_LT(max_strain(c, 0, 1), bound);
  EXPECT_LT(max_strain(c, 0, 2), bound);
  // No wind: it stays in its plane.
  for (int k = 0; k < c.per_curtain(); ++k)
    EXPECT_NEAR(c.points(0)[k].z, s.curtains.rods[0].z, 1e-9);
}

TEST(CustomCurtain, WindBlowsItDownwindByTheExpectedAngle) {
  const SceneSpec s = curtain_scene();  // wind 1.5 along +z, the curtain in the x-y plane
  ASSERT_GT(s.air.wind.z, 0.0);
  CustomBackend b;
  b.build(s);
  test::run_for(b, 10.0, s.dt);
  const auto& c = b.curtains();
  // Mean of the bottom row against the rod.
  Vec3 bottom{0.0};
  for (int k = 0; k < c.cols(); ++k) bottom += c.points(0)[c.per_curtain() - c.cols() + k];
  bottom /= double(c.cols());
  const Vec3 rod = b.house().p + s.curtains.rods[0];
  const double tan_measured = (bottom.z - rod.z) / (rod.y - bottom.y);
  EXPECT_GT(bottom.z - rod.z, 0.02) << "downwind";
  // Each particle carries m g down and S (w . n) n, n tilted by theta: a straight sheet hangs at
  // tan(theta) = S w cos^2 / (m g - S w cos sin). Solve by fixed point.
  const double area = (s.curtains.width / (c.cols() - 1)) * (s.curtains.height / (c.rows() - 1));
  const double sw = area * s.air.wind.z, mg = s.curtains.particle_mass * s.curtains.gravity;
  double th = 0.0;
  for (int i = 0; i < 50; ++i)
    th = std::atan(sw * std::cos(th) * std::cos(th) / (mg - sw * std::cos(th) * std::sin(th)));
  EXPECT_NEAR(tan_measured, std::tan(th), 0.05 * std::tan(th));
  std::printf("curtain in wind: tan(theta) measured %.4f, expected %.4f\n", tan_measured,
              std::tan(th));
}

TEST(CustomCurtain, FlyingHouseMakesItsOwnHeadwind) {
  // w = wind - house velocity: a house moving along -z blows its curtains toward +z.
  SceneSpec s = curtain_scene();
  s.air.wind = Vec3{0.0};
  s.house.fixed = false;
  s.balloons.count = 5;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 20.0, s.dt, test::thrust({0.0, 0.0, -1.2}));
  ASSERT_LT(b.house().v.z, -0.5);
  const auto& c = b.curtains();
  const Vec3 bottom = c.points(0)[c.per_curtain() - c.cols() / 2 - 1];
  EXPECT_GT(bottom.z - (b.house().p.z + s.curtains.rods[0].z), 0.01);
}

}  // namespace
}  // namespace lahaut
