// The custom solver's balloon contacts: the hashed-grid broad phase finds exactly the pairs that
// brute force finds; collisions keep momentum and never add kinetic energy; a crowded canopy
// keeps its strings unstretched and its overlaps small.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "custom/custom_backend.hpp"
#include "custom/spatial_hash.hpp"
#include "custom/worker.hpp"
#include "physics/test_util.hpp"
#include "rng.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

using custom::SpherePair;

std::vector<std::pair<int, int>> sorted_pairs(const std::vector<SpherePair>& in) {
  std::vector<std::pair<int, int>> out;
  for (const SpherePair& p : in) out.emplace_back(p.a, p.b);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> brute_force(const std::vector<Vec3>& c,
                                             const std::vector<double>& r, double margin) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < c.size(); ++i)
    for (size_t j = i + 1; j < c.size(); ++j)
      if (glm::length(c[j] - c[i]) < r[i] + r[j] + margin) out.emplace_back(int(i), int(j));
  return out;
}

TEST(CustomBroadPhase, FindsExactlyTheBruteForcePairsOnRandomSpheres) {
  Rng rng(42);
  custom::SpatialHash grid;
  std::vector<SpherePair> pairs;
  int total = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 300 + 400 * trial;
    const double box = 2.0 + trial;  // denser and sparser, across negative coordinates
    std::vector<Vec3> c(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) {
      c[i] = {rng.uniform(-box, box), rng.uniform(-box, box) + 10.0, rng.uniform(-box, box)};
      r[i] = rng.uniform(0.02, 0.3);
    }
    if (trial == 5)  // a few coincident and touching spheres
      for (int i = 0; i < 20; ++i)
        c[i + 20] = c[i] + Vec3{r[i] + r[i + 20], 0.0, 0.0} * (i % 2 ? 1.0 : 0.0);
    const double margin = 0.01 * trial;
    grid.find_pairs(c, r, margin, pairs);
    const auto expected = brute_force(c, r, margin);
    EXPECT_EQ(sorted_pairs(pairs), expected) << "trial " << trial;
    total += static_cast<int>(expected.size());
  }
  EXPECT_GT(total, 1000);  // the comparison covered many real pairs
}

TEST(CustomBroadPhase, TwoThreadsFindThePairsOfOneInTheSameOrder) {
  // The neighbour walk in two slabs on two threads: exactly the brute-force pairs, and the very
  // list (order included) that one thread gives, so that the contact solve is the same.
  Rng rng(7);
  custom::Worker two;
  two.set_threads(2);
  ASSERT_EQ(two.threads(), 2);
  custom::SpatialHash grid;
  for (int trial = 0; trial < 3; ++trial) {
    const int n = 2000 + 3000 * trial;
    const double box = 3.0 + 2.0 * trial;
    std::vector<Vec3> c(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) {
      c[i] = {rng.uniform(-box, box), rng.uniform(-box, box), rng.uniform(-box, box)};
      r[i] = rng.uniform(0.05, 0.3);
    }
    std::vector<SpherePair> one, both;
    grid.find_pairs(c, r, 0.02, one);
    grid.find_pairs(c, r, 0.02, both, &two);
    EXPECT_GT(grid.dims()[0], 2) << "trial " << trial;  // there were slabs to split
    ASSERT_EQ(one.size(), both.size()) << "trial " << trial;
    for (size_t k = 0; k < one.size(); ++k)
      ASSERT_TRUE(one[k].a == both[k].a && one[k].b == both[k].b) << "trial " << trial << " pair " << k;
    EXPECT_EQ(sorted_pairs(both), brute_force(c, r, 0.02)) << "trial " << trial;
    EXPECT_GT(one.size(), 1000u);
  }
}

TEST(CustomBroadPhase, IsDeterministicAndHandlesTinyInputs) {
  custom::SpatialHash grid;
  std::vector<SpherePair> a, b;
  std::vector<Vec3> none;
  std::vector<double> no_r;
  grid.find_pairs(none, no_r, 0.0, a);
  EXPECT_TRUE(a.empty());
  std::vector<Vec3> c{{0, 0, 0}, {0.1, 0, 0}, {5, 5, 5}};
  std::vector<double> r{0.1, 0.1, 0.1};
  grid.find_pairs(c, r, 0.0, a);
  grid.find_pairs(c, r, 0.0, b);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].a, 0);
  EXPECT_EQ(a[0].b, 1);
  ASSERT_EQ(b.size(), 1u);
}

// Two free balloons in empty space: no gravity, no buoyancy, no drag, far from the house.
SceneSpec empty_space(int count) {
  SceneSpec s = balloon_scene();
  s.balloons.count = count;
  s.gravity = Vec3{0.0};
  s.balloons.buoyancy = 0.0;
  s.balloons.drag = 0.0;
  s.balloons.free_lifetime = 1e9;
  return s;
}

double balloon_energy(const CustomBackend& b) {
  double e = 0.0;
  for (int i = 0; i < b.balloons().size(); ++i)
    e += 0.5 * b.spec().balloons.mass * glm::dot(b.balloons().v[i], b.balloons().v[i]);
  return e;
}

Vec3 balloon_momentum(const CustomBackend& b) {
  Vec3 m{0.0};
  for (int i = 0; i < b.balloons().size(); ++i) m += b.spec().balloons.mass * b.balloons().v[i];
  return m;
}

struct HeadOn {
  double energy_before, energy_after;
  Vec3 momentum_before, momentum_after;
  Vec3 v0, v1;
  double max_energy_seen;
};

HeadOn collide(double restitution) {
  SceneSpec s = empty_space(2);
  s.balloons.restitution = restitution;
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::release(2));
  b.balloons().p[0] = {20.0, 20.0, 0.0};
  b.balloons().p[1] = {22.0, 20.0, 0.0};
  b.balloons().v[0] = {1.0, 0.0, 0.0};
  b.balloons().v[1] = {-0.6, 0.0, 0.0};
  HeadOn r{};
  r.energy_before = balloon_energy(b);
  r.momentum_before = balloon_momentum(b);
  r.max_energy_seen = r.energy_before;
  test::run_for(b, 2.0, s.dt, {}, [&](const Backend&) {
    r.max_energy_seen = std::max(r.max_energy_seen, balloon_energy(b));
    EXPECT_LT(b.stats().max_penetration_ratio, 0.05);
  });
  r.energy_after = balloon_energy(b);
  r.momentum_after = balloon_momentum(b);
  r.v0 = b.balloons().v[0];
  r.v1 = b.balloons().v[1];
  return r;
}

TEST(CustomContacts, InelasticHeadOnKeepsMomentumAndLosesEnergy) {
  const HeadOn r = collide(0.0);
  EXPECT_LE(r.max_energy_seen, r.energy_before * (1.0 + 1e-12));
  EXPECT_NEAR(glm::length(r.momentum_after - r.momentum_before), 0.0, 1e-12);
  // Perfectly inelastic: they end with the common velocity (1 - 0.6) / 2 = 0.2.
  EXPECT_NEAR(r.v0.x, 0.2, 1e-9);
  EXPECT_NEAR(r.v1.x, 0.2, 1e-9);
  EXPECT_NEAR(r.energy_after, 0.5 * 2.0 * 0.2 * 0.2, 1e-9);
}

TEST(CustomContacts, ElasticHeadOnSwapsVelocitiesAndKeepsEnergy) {
  const HeadOn r = collide(1.0);
  EXPECT_LE(r.max_energy_seen, r.energy_before * (1.0 + 1e-12));
  EXPECT_NEAR(r.energy_after, r.energy_before, 1e-9);
  EXPECT_NEAR(glm::length(r.momentum_after - r.momentum_before), 0.0, 1e-12);
  EXPECT_NEAR(r.v0.x, -0.6, 1e-9);
  EXPECT_NEAR(r.v1.x, 1.0, 1e-9);
}

TEST(CustomContacts, InitialOverlapsDoNotBecomeEnergy) {
  // A jumble of overlapping balloons at rest, with no forces: projection separates them, and
  // since corrections never turn into velocity they stay at rest (PBD's v = dx / dt would not).
  SceneSpec s = empty_space(40);
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::release(40));
  Rng rng(7);
  for (int i = 0; i < 40; ++i) {
    b.balloons().p[i] = Vec3{20.0, 20.0, 0.0} + Vec3{rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8),
                                                     rng.uniform(-0.8, 0.8)};
    b.balloons().v[i] = Vec3{0.0};
  }
  b.step(s.dt, {});
  ASSERT_GT(b.stats().contacts, 0);
  test::run_for(b, 3.0, s.dt);
  EXPECT_EQ(balloon_energy(b), 0.0);
  EXPECT_LT(b.stats().max_penetration_ratio, 0.05);
}

TEST(CustomContacts, CollisionsInACrowdNeverAddKineticEnergy) {
  SceneSpec s = empty_space(60);
  s.balloons.restitution = 0.5;
  CustomBackend b;
  b.build(s);
  b.step(s.dt, test::release(60));
  Rng rng(9);
  for (int i = 0; i < 60; ++i) {
    b.balloons().p[i] =
        Vec3{20.0, 20.0, 0.0} + Vec3{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    b.balloons().v[i] = Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
  }
  const Vec3 momentum = balloon_momentum(b);
  const double initial = balloon_energy(b);
  double previous = initial;
  int touched = 0;
  test::run_for(b, 3.0, s.dt, {}, [&](const Backend&) {
    const double e = balloon_energy(b);
    EXPECT_LE(e, previous * (1.0 + 1e-12));
    previous = e;
    touched += b.stats().contacts;
  });
  EXPECT_GT(touched, 10);
  // Restitution 0.5 keeps a quarter of the normal relative kinetic energy of each collision, so
  // with that many contacts the crowd ends with clearly less energy than it started with.
  EXPECT_LT(previous, 0.9 * initial) << "initial " << initial << ", final " << previous;
  std::printf("crowd of 60: kinetic energy %.4f -> %.4f over %d contacts\n", initial, previous, touched);
  EXPECT_NEAR(glm::length(balloon_momentum(b) - momentum), 0.0, 1e-9);
}

TEST(CustomContacts, FiftyBalloonCanopyKeepsStretchAndPenetrationSmall) {
  SceneSpec s = seed_scene();
  s.balloons.count = 50;
  s.house.mass = 50.0 / (0.4 * std::exp(1.0));  // settles near y = H = 10 instead of shooting up
  s.house.drag = 10.0;
  CustomBackend b;
  b.build(s);
  double stretch = 0.0, ratio = 0.0, lowest = 1e9;
  int contacts = 0;
  test::run_for(b, 30.0, s.dt, test::thrust({0.4, 0.0, 0.0}), [&](const Backend&) {
    stretch = std::max(stretch, b.stats().max_string_stretch);
    ratio = std::max(ratio, b.stats().max_penetration_ratio);
    lowest = std::min(lowest, b.house().p.y);
    contacts = std::max(contacts, b.stats().contacts);
  });
  EXPECT_LT(stretch, 0.02);
  EXPECT_LT(ratio, 0.05);
  EXPECT_GE(lowest, s.ground.height);
  EXPECT_GT(contacts, 50) << "a crowded canopy";
  std::printf("50 balloons, 30 s: max stretch %.2e, max penetration ratio %.4f, house y %.2f\n",
              stretch, ratio, b.house().p.y);
  EXPECT_GT(b.house().p.y, 5.0);
  EXPECT_FALSE(b.stats().diverged) << b.stats().divergence;
}

}  // namespace
}  // namespace lahaut
