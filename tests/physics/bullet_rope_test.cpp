// Bullet backend, strings: each rope keeps its length while the house flies: the knot stays
// within the string's length of its anchor (the tether, under the 2% stretch bound), and the
// rope's polyline from the anchor to the knot is as long as the string, give or take the links'
// give under their load, whatever the number of link iterations the tuning chooses; a rope at
// rest sleeps with its balloon (stops moving) and wakes when the house is pushed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "balloon_factory.hpp"
#include "bullet/bullet_backend.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

constexpr double kStretchBound = 0.02;  // docs/performance.md: max string stretch under 2%

struct RopeLengths {
  double chord_max = -1.0;  // max over attached strings of |knot - anchor| / length - 1
  double poly_min = 1.0;    // min and max over attached strings of polyline / length - 1
  double poly_max = -1.0;
  double mean = 0.0;        // mean |polyline / length - 1|
};

RopeLengths rope_lengths(const WorldSnapshot& snap, const std::vector<BalloonInit>& inits) {
  RopeLengths r;
  int n = 0;
  for (size_t k = 0; k < snap.balloons.size() && k < inits.size(); ++k) {
    if (!snap.balloons[k].attached) continue;
    const uint32_t first = snap.string_offsets[k], last = snap.string_offsets[k + 1] - 1;
    double len = 0.0;
    for (uint32_t i = first + 1; i <= last; ++i)
      len += glm::length(snap.string_points[i] - snap.string_points[i - 1]);
    const double l = inits[k].string_length;
    const double e = len / l - 1.0;
    r.poly_min = std::min(r.poly_min, e);
    r.poly_max = std::max(r.poly_max, e);
    r.chord_max = std::max(r.chord_max, glm::length(snap.string_points[last] - snap.string_points[first]) / l - 1.0);
    r.mean += std::abs(e);
    ++n;
  }
  if (n > 0) r.mean /= n;
  return r;
}

// The most a rope's polyline can exceed its length: its links are springs K (mapped onto
// Bullet's links, bullet_materials.hpp: a link under a load F stretches by about F / K), and the
// load they carry is the interior particles' weight m g and damping c m v (F = -c m v, the
// particles moving with the house at speed v): T <= (n - 2) m (g + c v). The n - 1 links of rest
// length L / (n - 1) then give at most (n - 1) T / K over L.
double give_bound(const SceneSpec& spec, double house_speed) {
  const StringSpec& st = spec.strings;
  const double g = glm::length(spec.gravity);
  const double load = (st.particles - 2) * st.particle_mass * (g + st.damping * house_speed);
  return (st.particles - 1) * load / (st.stiffness * st.length);  // st.length: the shortest
}

struct Flight {
  RopeLengths worst;
  int samples = 0;
};

Flight fly(const bullet::Tuning& tuning, int balloons, double seconds) {
  SceneSpec spec = up_scene();
  spec.balloons.count = balloons;
  BalloonFactory factory(spec);
  const std::vector<BalloonInit> inits = factory.initial();
  BulletBackend backend(tuning, "bullet");
  backend.build(spec);
  WorldSnapshot snap;
  Flight f;
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  for (int i = 0; i < steps; ++i) {
    Controls c;
    if (i > steps / 2) c.thrust = {spec.thrust.max, 0.0, 0.0};
    backend.step(spec.dt, c);
    EXPECT_FALSE(backend.stats().diverged) << backend.stats().divergence;
    if (i % 10 != 9) continue;
    backend.snapshot(snap);
    const RopeLengths r = rope_lengths(snap, inits);
    const double give = give_bound(spec, glm::length(snap.house_velocity));
    EXPECT_LE(r.chord_max, kStretchBound) << "step " << i << ": a knot further than its length from its anchor";
    EXPECT_GE(r.poly_min, -kStretchBound) << "step " << i << ": a rope shorter than its string";
    EXPECT_LE(r.poly_max, give) << "step " << i << ": a rope longer than its links' give allows";
    f.worst.chord_max = std::max(f.worst.chord_max, r.chord_max);
    f.worst.poly_min = std::min(f.worst.poly_min, r.poly_min);
    f.worst.poly_max = std::max(f.worst.poly_max, r.poly_max);
    f.worst.mean = std::max(f.worst.mean, r.mean);
    ++f.samples;
  }
  return f;
}

TEST(BulletRope, RopesKeepTheirLength) {
  // The default iteration count first: every other count must give the same ropes (the links'
  // stiffness is mapped per iteration count, bullet_tuning.hpp).
  const bullet::Tuning defaults;
  const Flight reference = fly(defaults, 200, 6.0);
  ASSERT_GT(reference.samples, 30);
  for (int iterations : {1, 2, 4, 8}) {
    bullet::Tuning t;
    t.rope_iterations = iterations;
    const Flight f = fly(t, 200, 6.0);
    std::printf("rope iterations %d: polyline/length - 1 in [%.4f, %.4f], worst mean |error| %.4f, "
                "knot-anchor/length - 1 at most %.4f\n",
                iterations, f.worst.poly_min, f.worst.poly_max, f.worst.mean, f.worst.chord_max);
    // Within 1% of the default's (with up's motor at its cap the ropes bow by a third of their
    // length; from 1 to 8 iterations that changes by 1.6%, a spread the per-iteration mapping
    // keeps small but not nil).
    EXPECT_NEAR(f.worst.poly_max, reference.worst.poly_max, 0.01 * reference.worst.poly_max) << iterations << " iterations";
    EXPECT_NEAR(f.worst.mean, reference.worst.mean, 0.01 * reference.worst.mean) << iterations << " iterations";
  }
}

// The largest distance any rope node moved between two snapshots.
double largest_move(const WorldSnapshot& a, const WorldSnapshot& b) {
  if (a.string_points.size() != b.string_points.size()) return 1e30;
  double m = 0.0;
  for (size_t i = 0; i < a.string_points.size(); ++i)
    m = std::max(m, static_cast<double>(glm::length(a.string_points[i] - b.string_points[i])));
  return m;
}

TEST(BulletRope, RopesAtRestSleepWithTheirBalloonsAndWakeWhenPushed) {
  // A house held still (fixed) under a canopy: with nothing moving it, Bullet puts the balloons
  // to sleep after 2 s below its speed thresholds, and update_sleep (bullet_sleep.cpp) sends each
  // rope to sleep with its balloon, its nodes' velocities zeroed: nothing moves at all.
  SceneSpec spec = up_scene();
  spec.balloons.count = 60;
  spec.house.fixed = true;
  BulletBackend backend;
  ASSERT_TRUE(backend.tuning().sleeping);
  backend.build(spec);
  EXPECT_EQ(backend.stats().strings_awake, 60);
  WorldSnapshot before, after;
  int slept_at = -1;
  for (int i = 0; i < 20 * 60 && slept_at < 0; ++i) {
    backend.step(spec.dt, Controls{});
    if (backend.stats().strings_awake == 0) slept_at = i;
  }
  ASSERT_GE(slept_at, 0) << "the ropes never slept in 20 s";
  EXPECT_GE(slept_at * spec.dt, 2.0) << "asleep before Bullet's 2 s below the thresholds";
  backend.snapshot(before);
  for (int i = 0; i < 60; ++i) backend.step(spec.dt, Controls{});
  backend.snapshot(after);
  EXPECT_EQ(backend.stats().strings_awake, 0);
  EXPECT_EQ(largest_move(before, after), 0.0) << "a sleeping rope moved";
  EXPECT_EQ(backend.stats().balloons_attached, 60);

  // A control wakes every balloon and its rope, and the ropes move again.
  Controls push;
  push.thrust = {spec.thrust.max, 0.0, 0.0};
  backend.step(spec.dt, push);
  EXPECT_EQ(backend.stats().strings_awake, 60);
  backend.snapshot(before);
  for (int i = 0; i < 30; ++i) backend.step(spec.dt, push);
  backend.snapshot(after);
  EXPECT_GT(largest_move(before, after), 1e-3) << "woken ropes did not move";
  EXPECT_FALSE(backend.stats().diverged) << backend.stats().divergence;
}

}  // namespace
}  // namespace lahaut
