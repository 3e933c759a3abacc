// air.gusts (physics/air_gusts.hpp): the field itself (divergence free by finite differences,
// smooth, bounded, its rms speed the amplitude asked for, drawn from the seed), and what both
// backends make of it on `up`: the same scene and seed fly the same, the gusts change the flight,
// the canopy moves more within itself (kinetic energy up) and its balloons still never
// overlap past 5% of a radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/geometric.hpp>

#include "air_gusts.hpp"
#include "backend.hpp"
#include "rng.hpp"
#include "scenes/scenes.hpp"
#include "snapshot.hpp"

namespace lahaut {
namespace {

AirSpec gusty(double amplitude = 1.0, double length = 6.0, double time = 4.0) {
  AirSpec a;
  a.gusts = amplitude;
  a.gust_length = length;
  a.gust_time = time;
  return a;
}

double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// Random sample points in a 40-unit box around the origin, at random times in [0, 100) s.
struct Sample {
  Vec3 x;
  double t;
};
std::vector<Sample> samples(int n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i)
    out.push_back({{rng.uniform(-20, 20), rng.uniform(-5, 35), rng.uniform(-20, 20)}, rng.uniform(0, 100)});
  return out;
}

TEST(AirGusts, OffByDefaultAndAtZeroAmplitude) {
  EXPECT_FALSE(AirGusts().on());
  EXPECT_FALSE(AirGusts(AirSpec{}, 1).on());
  const AirGusts off(gusty(0.0), 1);
  EXPECT_FALSE(off.on());
  const Vec3 steady{-0.0, 1.5, 0.25};
  const Vec3 w = off.wind(steady, {1.0, 2.0, 3.0}, 4.0);
  EXPECT_EQ(0, std::memcmp(&w, &steady, sizeof w));  // the steady wind bit for bit (-0.0 too)
  EXPECT_EQ(off.at({1.0, 2.0, 3.0}, 4.0), Vec3(0.0));
}

TEST(AirGusts, DivergenceFreeByFiniteDifferences) {
  const AirGusts g(gusty(1.0, 6.0, 4.0), 7);
  ASSERT_TRUE(g.on());
  const double h = 1e-3;
  double worst_div = 0.0, mean_gradient = 0.0;
  const auto pts = samples(300, 11);
  for (const Sample& s : pts) {
    double div = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 d{0.0};
      d[axis] = h;
      const Vec3 du = (g.at(s.x + d, s.t) - g.at(s.x - d, s.t)) / (2.0 * h);
      div += du[axis];
      mean_gradient += norm(du) / (3.0 * pts.size());
    }
    worst_div = std::max(worst_div, std::abs(div));
  }
  // The derivatives themselves are of order amplitude * 2 pi / length (about 1): the field is far
  // from constant, and their sum is zero to the finite difference's truncation (h^2 k^3 ~ 1e-6).
  EXPECT_GT(mean_gradient, 0.2);
  EXPECT_LT(worst_div, 1e-5) << "mean |grad u| " << mean_gradient;
}

TEST(AirGusts, SmoothBoundedAndOfTheAskedSpeed) {
  const double amplitude = 0.8, length = 5.0, time = 3.0;
  const AirGusts g(gusty(amplitude, length, time), 3);
  const double bound = AirGusts::max_speed(gusty(amplitude));
  double sum2 = 0.0, worst_space = 0.0, worst_time = 0.0;
  const auto pts = samples(4000, 5);
  for (const Sample& s : pts) {
    const Vec3 u = g.at(s.x, s.t);
    EXPECT_LE(norm(u), bound + 1e-12);
    sum2 += glm::dot(u, u);
    // Lipschitz: a step of 1% of the length (or of the time scale) changes the gust by at most the
    // sum of |a_k| |k| (|a_k| w_k) times the step, and |k| <= 1.4 * 2 pi / length.
    const Vec3 dx{0.0, 0.0, 0.01 * length};
    worst_space = std::max(worst_space, norm(g.at(s.x + dx, s.t) - u) / norm(dx));
    worst_time = std::max(worst_time, norm(g.at(s.x, s.t + 0.01 * time) - u) / (0.01 * time));
  }
  const double k_max = 1.4 * 2.0 * M_PI;
  EXPECT_LE(worst_space, bound * k_max / length);
  EXPECT_LE(worst_time, bound * k_max / time);
  // The rms over space and time is the amplitude (each mode's mean square |a|^2 / 2).
  EXPECT_NEAR(std::sqrt(sum2 / pts.size()), amplitude, 0.15 * amplitude);
}

TEST(AirGusts, TheSeedDrawsTheField) {
  const AirGusts a(gusty(), 42), b(gusty(), 42), c(gusty(), 43);
  double same = 0.0, differ = 0.0;
  for (const Sample& s : samples(50, 9)) {
    same = std::max(same, norm(a.at(s.x, s.t) - b.at(s.x, s.t)));
    differ = std::max(differ, norm(a.at(s.x, s.t) - c.at(s.x, s.t)));
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(differ, 0.5);
  // follow() redraws on a change of a key or the seed, and keeps the field otherwise.
  AirGusts f;
  f.follow(gusty(), 42);
  EXPECT_EQ(f.at({1, 2, 3}, 4), a.at({1, 2, 3}, 4));
  f.follow(gusty(), 43);
  EXPECT_EQ(f.at({1, 2, 3}, 4), c.at({1, 2, 3}, 4));
  f.follow(gusty(0.0), 43);
  EXPECT_FALSE(f.on());
}

// ---- On the backends ----------------------------------------------------------------------

constexpr double kGust = 0.6;  // L/s: about a tenth of the balloons' terminal rise speed on `up`

SceneSpec up_with_gusts(double amplitude, uint64_t seed = 1) {
  SceneSpec s = up_scene();
  s.seed = seed;
  s.air.gusts = amplitude;
  return s;
}

uint64_t hash_after(const std::string& backend, const SceneSpec& spec, double seconds) {
  auto b = make_backend(backend);
  b->build(spec);
  const long n = std::lround(seconds / spec.dt);
  for (long i = 0; i < n; ++i) b->step(spec.dt, {});
  return b->state_hash();
}

class GustsOn : public ::testing::TestWithParam<std::string> {};

TEST_P(GustsOn, SameSeedSameFlightAnotherSeedAnother) {
  const uint64_t a = hash_after(GetParam(), up_with_gusts(kGust, 5), 2.0);
  EXPECT_EQ(a, hash_after(GetParam(), up_with_gusts(kGust, 5), 2.0));
  EXPECT_NE(a, hash_after(GetParam(), up_with_gusts(kGust, 6), 2.0));
  EXPECT_NE(a, hash_after(GetParam(), up_with_gusts(0.0, 5), 2.0));  // the gusts change the flight
}

// The field is drawn from the restored scene's keys and seed: a saved state goes on with the same
// gusts as the flight it was saved from.
TEST_P(GustsOn, ARestoredStateGoesOnInTheSameGusts) {
  const SceneSpec spec = up_with_gusts(kGust, 5);
  auto a = make_backend(GetParam());
  a->build(spec);
  for (int i = 0; i < 30; ++i) a->step(spec.dt, {});
  const std::vector<uint8_t> saved = a->save_state();
  for (int i = 0; i < 30; ++i) a->step(spec.dt, {});
  auto b = make_backend(GetParam());
  b->restore_state(saved);
  for (int i = 0; i < 30; ++i) b->step(spec.dt, {});
  EXPECT_EQ(a->state_hash(), b->state_hash());
}

struct Flight {
  double canopy_energy = 0.0;  // mean over the last 10 s of sum 1/2 m |v - v_mean|^2, attached balloons
  double worst_overlap = 0.0;  // max_penetration_ratio over the whole flight
  bool diverged = false;
};

Flight fly(const std::string& backend, const SceneSpec& spec, double seconds) {
  auto b = make_backend(backend);
  b->build(spec);
  Flight f;
  WorldSnapshot snap;
  const long n = std::lround(seconds / spec.dt);
  int measured = 0;
  for (long i = 0; i < n; ++i) {
    b->step(spec.dt, {});
    const StepStats st = b->stats();
    f.worst_overlap = std::max(f.worst_overlap, st.max_penetration_ratio);
    f.diverged = f.diverged || st.diverged;
    if (i < n / 2) continue;
    b->snapshot(snap);
    // The canopy's own motion: relative to the attached balloons' mean velocity, so that the
    // canopy carried along as a whole (the house rising, the wind's drift) does not count.
    glm::dvec3 mean{0.0};
    int k = 0;
    for (const BalloonView& v : snap.balloons)
      if (v.attached) mean += glm::dvec3(v.velocity), ++k;
    mean /= std::max(1, k);
    double e = 0.0;
    for (const BalloonView& v : snap.balloons) {
      if (!v.attached) continue;
      const glm::dvec3 dv = glm::dvec3(v.velocity) - mean;
      e += 0.5 * spec.balloons.mass * glm::dot(dv, dv);
    }
    f.canopy_energy += e;
    ++measured;
  }
  f.canopy_energy /= std::max(1, measured);
  return f;
}

TEST_P(GustsOn, TheCanopyLivesAndHoldsTogether) {
  const Flight calm = fly(GetParam(), up_with_gusts(0.0), 20.0);
  const Flight gusts = fly(GetParam(), up_with_gusts(kGust), 20.0);
  ASSERT_FALSE(calm.diverged);
  ASSERT_FALSE(gusts.diverged);
  EXPECT_GT(gusts.canopy_energy, 5.0 * calm.canopy_energy)
      << "calm " << calm.canopy_energy << ", gusts " << gusts.canopy_energy;
  EXPECT_LT(gusts.worst_overlap, 0.05) << "calm " << calm.worst_overlap;
  std::printf("%s: canopy kinetic energy (relative to its mean velocity, last 10 s) calm %.4g, gusts %.4g; worst "
              "overlap calm %.4f, gusts %.4f of a radius\n",
              GetParam().c_str(), calm.canopy_energy, gusts.canopy_energy, calm.worst_overlap,
              gusts.worst_overlap);
}

// The house's own drag sees the gust at the house. No balloons, no curtains and no gravity: the
// house, in the air, is moved by its drag alone, M dv/dt = c (w(x, t) - v), w the gust at the
// house. Its momentum follows the drag's impulse, integrated here from the field itself along the
// path it flew; without gusts it stays where it is.
TEST_P(GustsOn, TheHousesDragSeesTheGustAtTheHouse) {
  SceneSpec spec = up_with_gusts(1.0, 3);
  spec.balloons.count = 0;
  spec.curtains.count = 0;
  spec.gravity = {0.0, 0.0, 0.0};
  spec.house.position = {0.0, 6.0, 0.0};
  spec.house.mass = 2.0;
  spec.house.drag = 2.0;  // a second to take up the gust's speed
  const AirGusts field(spec.air, spec.seed);
  auto b = make_backend(GetParam());
  b->build(spec);
  WorldSnapshot snap;
  b->snapshot(snap);
  Vec3 impulse{0.0};
  const glm::dvec3 v0(snap.house_velocity);
  for (int i = 0; i < 180; ++i) {
    b->snapshot(snap);
    const Vec3 x = glm::dvec3(snap.house_position);
    b->step(spec.dt, {});
    WorldSnapshot after;
    b->snapshot(after);
    // The drag over the step, its velocity taken at the step's end (both backends' drag is
    // implicit in the velocity) and the gust at its start.
    impulse += spec.dt * spec.house.drag * (field.at(x, snap.time) - Vec3(glm::dvec3(after.house_velocity)));
  }
  ASSERT_FALSE(b->stats().diverged);
  b->snapshot(snap);
  const Vec3 dp = spec.house.mass * (Vec3(glm::dvec3(snap.house_velocity)) - v0);
  ASSERT_GT(norm(dp), 0.5) << "the gusts did not push the house";
  EXPECT_LT(norm(dp - impulse), 0.03 * norm(impulse))
      << "momentum " << dp.x << " " << dp.y << " " << dp.z << ", drag impulse " << impulse.x << " " << impulse.y
      << " " << impulse.z;
  std::printf("%s: the house's momentum change %.4f, the drag's impulse %.4f, difference %.2e\n", GetParam().c_str(),
              norm(dp), norm(impulse), norm(dp - impulse));
  // Calm: it does not move.
  spec.air.gusts = 0.0;
  auto calm = make_backend(GetParam());
  calm->build(spec);
  for (int i = 0; i < 180; ++i) calm->step(spec.dt, {});
  calm->snapshot(snap);
  EXPECT_LT(glm::length(glm::dvec3(snap.house_velocity)), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, GustsOn, ::testing::ValuesIn(backend_names()));

}  // namespace
}  // namespace lahaut
