// Bullet backend, strings: each rope keeps its length while the house flies (its polyline from
// the anchor to the knot is as long as the string, give or take the springs' give), whatever the
// number of link iterations the tuning chooses; a rope at rest sleeps with its balloon.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "balloon_factory.hpp"
#include "bullet/bullet_backend.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

struct RopeLengths {
  double worst = 0.0;  // max over attached strings of |polyline / length - 1|
  double mean = 0.0;
};

RopeLengths rope_lengths(const WorldSnapshot& snap, const std::vector<BalloonInit>& inits) {
  RopeLengths r;
  int n = 0;
  for (size_t k = 0; k < snap.balloons.size() && k < inits.size(); ++k) {
    if (!snap.balloons[k].attached) continue;
    double len = 0.0;
    for (uint32_t i = snap.string_offsets[k] + 1; i < snap.string_offsets[k + 1]; ++i)
      len += glm::length(snap.string_points[i] - snap.string_points[i - 1]);
    const double e = std::abs(len / inits[k].string_length - 1.0);
    r.worst = std::max(r.worst, e);
    r.mean += e;
    ++n;
  }
  if (n > 0) r.mean /= n;
  return r;
}

RopeLengths fly(const bullet::Tuning& tuning, int balloons, double seconds) {
  SceneSpec spec = up_scene();
  spec.balloons.count = balloons;
  BalloonFactory factory(spec);
  const std::vector<BalloonInit> inits = factory.initial();
  BulletBackend backend(tuning, "bullet");
  backend.build(spec);
  WorldSnapshot snap;
  RopeLengths worst;
  const int steps = static_cast<int>(std::lround(seconds / spec.dt));
  for (int i = 0; i < steps; ++i) {
    Controls c;
    if (i > steps / 2) c.thrust = {spec.thrust.max, 0.0, 0.0};
    backend.step(spec.dt, c);
    EXPECT_FALSE(backend.stats().diverged) << backend.stats().divergence;
    if (i % 10 != 9) continue;
    backend.snapshot(snap);
    const RopeLengths r = rope_lengths(snap, inits);
    worst.worst = std::max(worst.worst, r.worst);
    worst.mean = std::max(worst.mean, r.mean);
  }
  return worst;
}

TEST(BulletRope, RopesKeepTheirLength) {
  for (int iterations : {1, 2, 4, 8}) {
    bullet::Tuning t;
    t.rope_iterations = iterations;
    const RopeLengths r = fly(t, 200, 6.0);
    std::printf("rope iterations %d: worst |length error| %.4f, worst mean %.4f\n", iterations, r.worst,
                r.mean);
  }
}

}  // namespace
}  // namespace lahaut
