// The custom solver's strings: the tridiagonal solve is exact, backward Euler stays bounded at
// any stiffness and step, the resting shape is the analytic one, and strings at rest collapse to
// their ends and re-expand when disturbed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "custom/custom_backend.hpp"
#include "custom/tridiagonal.hpp"
#include "physics/test_util.hpp"
#include "rng.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// Dense Gaussian elimination, the reference for the Thomas solve.
std::vector<Vec3> dense_solve(int n, double first, double diag, double off, std::vector<Vec3> r) {
  std::vector<std::vector<double>> a(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i) {
    a[i][i] = i == 0 ? first : diag;
    if (i > 0) a[i][i - 1] = off;
    if (i + 1 < n) a[i][i + 1] = off;
  }
  for (int k = 0; k < n; ++k)
    for (int i = k + 1; i < n; ++i) {
      const double f = a[i][k] / a[k][k];
      for (int j = k; j < n; ++j) a[i][j] -= f * a[k][j];
      r[i] -= f * r[k];
    }
  for (int i = n - 1; i >= 0; --i) {
    for (int j = i + 1; j < n; ++j) r[i] -= a[i][j] * r[j];
    r[i] /= a[i][i];
  }
  return r;
}

TEST(CustomStrings, ThomasSolveMatchesDenseElimination) {
  Rng rng(3);
  for (int n : {1, 2, 8, 30}) {
    for (bool neumann : {false, true}) {
      const double k = 300.0, base = 3600.0 + 480.0;
      const double diag = base + 2.0 * k, first = neumann ? base + k : diag;
      std::vector<Vec3> r(n);
      for (auto& v : r) v = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
      custom::TridiagonalFactor f;
      f.factor(n, first, diag, -k);
      std::vector<Vec3> x = r;
      f.solve(x.data());
      const std::vector<Vec3> ref = dense_solve(n, first, diag, -k, r);
      for (int i = 0; i < n; ++i)
        EXPECT_NEAR(glm::length(x[i] - ref[i]), 0.0, 1e-12) << n << " " << neumann;
    }
  }
}

SceneSpec one_string(double stiffness, double dt) {
  SceneSpec s = balloon_scene();
  s.strings.stiffness = stiffness;
  s.dt = dt;
  return s;
}

double max_distance_from_chord(const CustomBackend& b, int s) {
  const int n = b.strings().particles();
  const Vec3* p = b.strings().points(s);
  const Vec3 a = p[0], d = p[n - 1] - p[0];
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = std::clamp(glm::dot(p[k] - a, d) / glm::dot(d, d), 0.0, 1.0);
    worst = std::max(worst, glm::length(p[k] - (a + t * d)));
  }
  return worst;
}

class StringStability : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(StringStability, StaysBoundedAfterAKickAtAnyStiffnessAndStep) {
  const auto [stiffness, dt] = GetParam();
  SceneSpec s = one_string(stiffness, dt);
  s.strings.sleep_age = 1e9;
  CustomBackend b;
  b.build(s);
  b.step(dt, {});
  // Kick the middle particle far off: an explicit integrator at K dt^2 / m >> 4 explodes here.
  const int n = b.strings().particles();
  b.strings().points(0)[n / 2] += Vec3{3.0, 0.0, -2.0};
  b.strings().x[n / 2 + 1] += Vec3{0.0, 5.0, 0.0};
  const double kick = max_distance_from_chord(b, 0);
  ASSERT_GT(kick, 3.0);
  double now = kick;
  for (int i = 0; i < 200; ++i) {
    b.step(dt, {});
    ASSERT_FALSE(b.stats().diverged) << b.stats().divergence;
    now = max_distance_from_chord(b, 0);
    EXPECT_LT(now, kick) << "step " << i;  // never grows past the kick
    for (int k = 0; k < n; ++k) EXPECT_LT(glm::length(b.strings().velocities(0)[k]), 1e3);
  }
  EXPECT_LT(now, 0.1);  // and dies out
}

INSTANTIATE_TEST_SUITE_P(KAndDt, StringStability,
                         ::testing::Combine(::testing::Values(300.0, 1e5),
                                            ::testing::Values(1.0 / 60.0, 0.1, 0.5)));

TEST(CustomStrings, RestingVerticalStringHasTheAnalyticSag) {
  // At rest, K (x_{i-1} - 2 x_i + x_{i+1}) + m g = 0 with both ends pinned: the chord minus the
  // discrete parabola (m |g| / 2K) i (N - 1 - i).
  SceneSpec s = balloon_scene();
  s.strings.sleep_age = 1e9;
  CustomBackend b;
  b.build(s);
  test::run_for(b, 40.0, s.dt);
  const int n = b.strings().particles();
  const Vec3* p = b.strings().points(0);
  const double sag = s.strings.particle_mass * 0.4 / (2.0 * s.strings.stiffness);
  for (int i = 0; i < n; ++i) {
    const Vec3 chord = p[0] + (p[n - 1] - p[0]) * (double(i) / (n - 1));
    EXPECT_NEAR(p[i].y, chord.y - sag * i * (n - 1 - i), 1e-6) << i;
    EXPECT_NEAR(p[i].x, chord.x, 1e-6);
  }
  EXPECT_GT(sag * 4 * 5, 0.01);  // the sag is really there to be seen
}

TEST(CustomStrings, AtRestItCollapsesToItsEndsAndADisturbanceExpandsIt) {
  const SceneSpec s = balloon_scene();
  CustomBackend b;
  b.build(s);
  ASSERT_EQ(b.stats().strings_awake, 1);
  test::run_for(b, 25.0, s.dt);
  EXPECT_EQ(b.stats().strings_awake, 0);
  WorldSnapshot snap;
  b.snapshot(snap);
  ASSERT_EQ(snap.string_offsets.size(), 2u);
  EXPECT_EQ(snap.string_offsets[1] - snap.string_offsets[0], 2u);
  // The collapsed string still runs from the anchor to the knot.
  const Vec3 anchor = b.balloons().anchor_world(0, b.house().p);
  EXPECT_NEAR(glm::length(glm::dvec3(snap.string_points[0]) - anchor), 0.0, 1e-5);
  EXPECT_NEAR(glm::length(glm::dvec3(snap.string_points[1]) - b.balloons().knot(0)), 0.0, 1e-5);
  // It stays asleep while nothing happens ...
  test::run_for(b, 5.0, s.dt);
  EXPECT_EQ(b.stats().strings_awake, 0);

  // ... and a gust that pushes the balloon wakes it, at full resolution again.
  SceneSpec gust = s;
  gust.air.wind = {1.0, 0.0, 0.0};
  b.update_params(gust);
  test::run_for(b, 0.5, s.dt);
  EXPECT_EQ(b.stats().strings_awake, 1);
  b.snapshot(snap);
  EXPECT_EQ(snap.string_offsets[1] - snap.string_offsets[0],
            static_cast<uint32_t>(s.strings.particles));
  // Re-expanded between its ends: no particle flung away.
  EXPECT_LT(max_distance_from_chord(b, 0), 0.2);
}

TEST(CustomStrings, ThrustOnTheHouseWakesSleepingStrings) {
  const SceneSpec s = seed_scene();
  CustomBackend b;
  b.build(s);
  test::run_for(b, 60.0, s.dt);
  const int asleep = 5 - b.stats().strings_awake;
  ASSERT_GE(asleep, 3) << "the seed canopy settles";
  test::run_for(b, 0.25, s.dt, test::thrust({0.4, 0.0, 0.0}));
  EXPECT_EQ(b.stats().strings_awake, 5);
}

TEST(CustomStrings, ReleasedStringHangsFromTheKnot) {
  SceneSpec s = balloon_scene();
  CustomBackend b;
  b.build(s);
  test::run_for(b, 25.0, s.dt);
  ASSERT_EQ(b.stats().strings_awake, 0);
  b.step(s.dt, test::release(1));
  EXPECT_EQ(b.stats().strings_awake, 1) << "released strings wake up";
  // Cut loose, the string has no stored energy to give: within the first 10 steps the balloon
  // rises from rest at most at (buoyancy - weight) / mass, and the string follows it, so the
  // kinetic energy stays below (1 + N m) (a t)^2 / 2. (A zero-rest-length chain cut loose
  // snaps into the knot with K L^2 / 2(N-1) = 267 of stretch energy.)
  const int n = b.strings().particles();
  const double a = (s.balloons.buoyancy - s.balloons.mass * std::abs(s.gravity.y)) / s.balloons.mass;
  for (int k = 1; k <= 10; ++k) {
    b.step(s.dt, {});
    const double v = a * (k + 1) * s.dt;
    EXPECT_LT(b.stats().kinetic_energy, 0.5 * (s.balloons.mass + n * s.strings.particle_mass) * v * v)
        << "step " << k << " after the release";
  }
  test::run_for(b, 2.0, s.dt);
  const Vec3* p = b.strings().points(0);
  const Vec3 anchor = b.balloons().anchor_world(0, b.house().p);
  EXPECT_GT(glm::length(p[0] - anchor), 2.0);
  EXPECT_NEAR(glm::length(p[n - 1] - b.balloons().knot(0)), 0.0, 1e-12);
  // It trails below the rising balloon, inextensible and nearly straight: its own length.
  double length = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    EXPECT_LT(p[k].y, p[k + 1].y);
    length += glm::length(p[k + 1] - p[k]);
  }
  EXPECT_LE(length, b.balloons().length[0] * (1.0 + 1e-9));
  EXPECT_GT(length, 0.95 * b.balloons().length[0]);
}

}  // namespace
}  // namespace lahaut
