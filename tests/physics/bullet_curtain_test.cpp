// Bullet backend, curtains: reported row-major with row 0 on the rod, the top row stays on the
// rod while the house flies, the wind blows them downwind, gravity makes them hang.
#include <gtest/gtest.h>

#include <cmath>

#include "bullet/bullet_backend.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

glm::vec3 rod_point(const SceneSpec& spec, const WorldSnapshot& snap, int curtain, int col) {
  const CurtainSpec& c = spec.curtains;
  const glm::vec3 rod = snap.house_position + glm::vec3(c.rods[curtain]);
  return rod +
         glm::vec3(static_cast<float>(-0.5 * c.width + c.width * col / (c.cols - 1)), 0.0f, 0.0f);
}

double mean_z_offset(const CurtainView& c, double rod_z, int row) {
  double z = 0.0;
  for (int col = 0; col < c.cols; ++col) z += c.points[row * c.cols + col].z - rod_z;
  return z / c.cols;
}

TEST(BulletCurtain, ReportedRowMajorFromTheRodDown) {
  const SceneSpec spec = seed_scene();
  BulletBackend backend;
  backend.build(spec);
  for (int i = 0; i < 60; ++i) backend.step(spec.dt, Controls{});
  WorldSnapshot snap;
  backend.snapshot(snap);
  ASSERT_EQ(snap.curtains.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const CurtainView& c = snap.curtains[k];
    ASSERT_EQ(c.rows, spec.curtains.rows);
    ASSERT_EQ(c.cols, spec.curtains.cols);
    ASSERT_EQ(c.points.size(), static_cast<size_t>(c.rows * c.cols));
    for (int col = 0; col < c.cols; ++col)
      EXPECT_LT(glm::length(c.points[col] - rod_point(spec, snap, k, col)), 1e-4f)
          << "curtain " << k << " col " << col;
    // Columns run along +x, rows hang down one below the other.
    EXPECT_LT(c.points[0].x, c.points[c.cols - 1].x);
    for (int r = 1; r < c.rows; ++r)
      EXPECT_LT(c.points[r * c.cols + 3].y, c.points[(r - 1) * c.cols + 3].y) << r;
  }
}

TEST(BulletCurtain, TopRowStaysOnTheRodWhileTheHouseMoves) {
  SceneSpec spec = seed_scene();
  spec.balloons.count = 8;
  BulletBackend backend;
  backend.build(spec);
  WorldSnapshot snap;
  Controls c;
  c.thrust = {spec.thrust.max, 0.0, -spec.thrust.max};
  double worst = 0.0;
  for (int i = 0; i < 600; ++i) {
    backend.step(spec.dt, c);
    backend.snapshot(snap);
    for (int k = 0; k < 2; ++k)
      for (int col = 0; col < spec.curtains.cols; ++col)
        worst = std::max(worst, static_cast<double>(glm::length(snap.curtains[k].points[col] -
                                                                rod_point(spec, snap, k, col))));
  }
  EXPECT_GT(glm::length(snap.house_velocity), 0.5);  // the house did move
  EXPECT_GT(snap.house_position.y, 1.0);
  EXPECT_LT(worst, 1e-4);
  // And the rest of the cloth came along: its bottom hangs below its rod.
  const CurtainView& cv = snap.curtains[0];
  const glm::vec3 bottom = cv.points[(cv.rows - 1) * cv.cols + cv.cols / 2];
  EXPECT_LT(glm::length(glm::vec2(bottom.x, bottom.z) -
                        glm::vec2(rod_point(spec, snap, 0, cv.cols / 2).x,
                                  rod_point(spec, snap, 0, cv.cols / 2).z)),
            1.5f);
}

TEST(BulletCurtain, HangsUnderGravityWithoutWind) {
  SceneSpec spec = curtain_scene();
  spec.air.wind = {0.0, 0.0, 0.0};
  BulletBackend backend;
  backend.build(spec);
  for (int i = 0; i < 600; ++i) backend.step(spec.dt, Controls{});
  WorldSnapshot snap;
  backend.snapshot(snap);
  const CurtainView& c = snap.curtains[0];
  const double rod_y = spec.curtains.rods[0].y;
  const double drop = rod_y - c.points[(c.rows - 1) * c.cols + c.cols / 2].y;
  EXPECT_GT(drop, spec.curtains.height * 0.98);  // hangs its full height...
  EXPECT_LT(drop, spec.curtains.height * 1.25);  // ...stretched a little by its weight
  EXPECT_NEAR(mean_z_offset(c, spec.curtains.rods[0].z, c.rows - 1), 0.0,
              1e-3);                                // no wind, no lean
  EXPECT_LT(backend.stats().kinetic_energy, 1e-3);  // at rest
}

TEST(BulletCurtain, WindBlowsItDownwind) {
  const SceneSpec spec = curtain_scene();  // wind (0, 0, 1.5)
  BulletBackend backend;
  backend.build(spec);
  for (int i = 0; i < 600; ++i) backend.step(spec.dt, Controls{});
  WorldSnapshot snap;
  backend.snapshot(snap);
  const CurtainView& c = snap.curtains[0];
  const double bottom = mean_z_offset(c, spec.curtains.rods[0].z, c.rows - 1);
  const double middle = mean_z_offset(c, spec.curtains.rods[0].z, c.rows / 2);
  EXPECT_GT(bottom, 0.05);    // downwind (+z)...
  EXPECT_GT(bottom, middle);  // ...more so further from the rod
  EXPECT_GT(middle, 0.0);
  // Small-angle estimate: the push S (w . n) n = S w on each node against its weight m g leans
  // the cloth by about S w / (m g): the bottom row about height * that downwind.
  const CurtainSpec& cs = spec.curtains;
  const double cell = (cs.width / (cs.cols - 1)) * (cs.height / (cs.rows - 1));
  const double lean = cell * 1.5 / (cs.particle_mass * cs.gravity);
  EXPECT_NEAR(bottom, cs.height * lean, 0.25 * cs.height * lean);

  // Twice the wind, twice the push (the pressure is linear in w): about twice the lean.
  SceneSpec windier = spec;
  windier.air.wind = {0.0, 0.0, 3.0};
  BulletBackend b2;
  b2.build(windier);
  for (int i = 0; i < 600; ++i) b2.step(spec.dt, Controls{});
  b2.snapshot(snap);
  EXPECT_NEAR(mean_z_offset(snap.curtains[0], spec.curtains.rods[0].z, c.rows - 1), 2.0 * bottom,
              0.2 * bottom);
}

TEST(BulletCurtain, RelativeWindOfAMovingHouseBlowsItBack) {
  SceneSpec spec = curtain_scene();
  spec.air.wind = {0.0, 0.0, 0.0};
  spec.house.fixed = false;
  spec.balloons.count = 4;  // floats at zero net weight; the thrust then moves it
  BulletBackend backend;
  backend.build(spec);
  Controls c;
  c.thrust = {0.0, 0.0, spec.thrust.max};  // forward, toward +z
  for (int i = 0; i < 600; ++i) backend.step(spec.dt, c);
  WorldSnapshot snap;
  backend.snapshot(snap);
  EXPECT_GT(snap.house_velocity.z, 0.5);
  const CurtainView& cv = snap.curtains[0];
  const double rod_z = snap.house_position.z + spec.curtains.rods[0].z;
  EXPECT_LT(mean_z_offset(cv, rod_z, cv.rows - 1), -0.02);  // blown back, toward -z
}

}  // namespace
}  // namespace lahaut
