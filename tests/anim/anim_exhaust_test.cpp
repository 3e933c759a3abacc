// Exhaust pipes: the idle puff period, particle lifetimes, the travelling bulge's speed, the
// boost's bell and flames switching with the motor, determinism and the back-to-front sort.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "anim/exhaust.hpp"
#include "rng.hpp"

namespace lahaut::anim {
namespace {

constexpr float kDt = 1.0f / 60.0f;

void expect_alive_and_young(const Exhaust& ex) {
  const ExhaustSpec& s = ex.spec();
  for (const Particle& q : ex.particles()) {
    ASSERT_GE(q.age, 0.0f);
    ASSERT_LT(q.age, q.lifetime);
    ASSERT_LE(q.lifetime, q.kind == ParticleKind::kSmoke ? s.smoke_lifetime : s.flame_lifetime);
  }
}

// s of the highest bulge_at over [0, 1].
float peak_s(const Exhaust& ex, int pipe) {
  float best = -1, at = 0;
  for (int k = 0; k <= 4000; ++k) {
    const float s = k / 4000.0f, b = ex.bulge_at(pipe, s);
    if (b > best) best = b, at = s;
  }
  return at;
}

TEST(Exhaust, IdlePipesPuffEveryPeriodAndNothingOutlivesItsLifetime) {
  ExhaustSpec spec;
  Exhaust ex(spec);
  ExhaustInputs in;
  in.house_position = {0, 2.2f, 0};
  std::vector<std::vector<double>> step_times(ex.pipe_count()), exact(ex.pipe_count());
  for (int s = 0; s < 600; ++s) {
    std::vector<int> before;
    for (int p = 0; p < ex.pipe_count(); ++p) before.push_back(ex.pipe_state(p).puffs);
    ex.step(kDt, in);
    expect_alive_and_young(ex);
    for (int p = 0; p < ex.pipe_count(); ++p)
      if (ex.pipe_state(p).puffs != before[p]) {
        ASSERT_EQ(ex.pipe_state(p).puffs, before[p] + 1);
        step_times[p].push_back(ex.time());
        exact[p].push_back(ex.pipe_state(p).last_puff_time);
      }
  }
  EXPECT_EQ(ex.smoke_count() > 0, true);
  EXPECT_EQ(ex.flame_count(), 0);
  for (int p = 0; p < ex.pipe_count(); ++p) {
    ASSERT_GE(step_times[p].size(), 9u);
    for (size_t k = 1; k < step_times[p].size(); ++k) {
      const double gap = step_times[p][k] - step_times[p][k - 1];
      EXPECT_GE(gap, spec.smoke_period - kDt - 1e-6) << "pipe " << p;
      EXPECT_LE(gap, spec.smoke_period + kDt + 1e-6) << "pipe " << p;
      EXPECT_NEAR(exact[p][k] - exact[p][k - 1], spec.smoke_period, 1e-6);
    }
  }
  // The second pipe runs half a period behind the first.
  EXPECT_NEAR(std::fmod(exact[1][0] - exact[0][0] + 10.0, 1.0), 0.5, 1e-6);
  // Steady state: at most lifetime / period puffs of smoke_per_puff alive per pipe.
  EXPECT_LE(ex.smoke_count(),
            ex.pipe_count() * spec.smoke_per_puff *
                static_cast<int>(std::ceil(spec.smoke_lifetime / spec.smoke_period)));
}

TEST(Exhaust, SmokeGrowsAndFades) {
  Exhaust ex{ExhaustSpec{}};
  ExhaustInputs in;
  for (int s = 0; s < 300; ++s) ex.step(kDt, in);
  std::vector<Particle> smoke;
  for (const Particle& q : ex.particles())
    if (q.kind == ParticleKind::kSmoke) smoke.push_back(q);
  ASSERT_GT(smoke.size(), 8u);
  std::sort(smoke.begin(), smoke.end(), [](const Particle& a, const Particle& b) {
    return a.age / a.lifetime < b.age / b.lifetime;
  });
  for (size_t k = 1; k < smoke.size(); ++k) {
    EXPECT_GE(smoke[k].size, smoke[k - 1].size);
    if (smoke[k - 1].age / smoke[k - 1].lifetime > 0.05f) {
      EXPECT_LE(smoke[k].alpha, smoke[k - 1].alpha);
    }
  }
  EXPECT_LE(smoke.front().size, ex.spec().smoke_size1);
  EXPECT_GE(smoke.front().size, ex.spec().smoke_size0);
  for (const Particle& q : smoke) EXPECT_LE(q.alpha, ex.spec().smoke_alpha);
  // Billboards mirror the particles for the instanced draw.
  ASSERT_EQ(ex.billboards().size(), ex.particles().size());
  const Billboard& b = ex.billboards()[0];
  EXPECT_EQ(b.position, ex.particles()[0].position);
  EXPECT_EQ(b.size, ex.particles()[0].size);
  EXPECT_EQ(b.color.a, ex.particles()[0].alpha);
}

TEST(Exhaust, BulgePeakTravelsAtTheStatedSpeed) {
  ExhaustSpec spec;
  Exhaust ex(spec);
  ExhaustInputs in;
  // Pipe 0 starts a puff on the first step; its peak passes s = 0 at t = 3 w / c.
  const double t_puff = 3.0 * spec.bulge_width / spec.bulge_speed;
  for (int s = 0; s < 15; ++s) ex.step(kDt, in);
  const double ta = ex.time();
  const float sa = peak_s(ex, 0);
  EXPECT_NEAR(ex.bulge_at(0, sa), 1.0f + spec.bulge_amplitude, 1e-4f);
  EXPECT_NEAR(ex.radius_at(0, sa), spec.pipes[0].radius * (1.0f + spec.bulge_amplitude), 1e-6f);
  for (int s = 0; s < 12; ++s) ex.step(kDt, in);
  const double tb = ex.time();
  const float sb = peak_s(ex, 0);
  ASSERT_GT(sa, 0.05f);
  ASSERT_LT(sb, 0.95f);
  EXPECT_NEAR((sb - sa) / (tb - ta), spec.bulge_speed, 0.01 * spec.bulge_speed);
  EXPECT_NEAR(sa, spec.bulge_speed * (ta - t_puff), 1e-3);
  // The Gaussian profile around the peak: r0 (1 + A exp(-x^2 / 2w^2)).
  const float x = 0.1f;
  EXPECT_NEAR(
      ex.bulge_at(0, sb + x),
      1 + spec.bulge_amplitude * std::exp(-x * x / (2 * spec.bulge_width * spec.bulge_width)),
      2e-3f);
  // The puff leaves as the peak reaches the mouth.
  for (int s = 0; s < 12; ++s) ex.step(kDt, in);
  EXPECT_EQ(ex.pipe_state(0).puffs, 1);
  EXPECT_NEAR(ex.pipe_state(0).last_puff_time, t_puff + 1.0 / spec.bulge_speed, 1e-6);
  // radius_profile samples radius_at evenly.
  std::vector<float> prof(11);
  ex.radius_profile(0, prof);
  for (int k = 0; k <= 10; ++k) EXPECT_FLOAT_EQ(prof[k], ex.radius_at(0, k / 10.0f));
}

TEST(Exhaust, BoostOpensTheBellProgressivelyAndFiresFlamesOnlyWhileOn) {
  ExhaustSpec spec;
  Exhaust ex(spec);
  ExhaustInputs in;
  in.house_position = {0, 2.2f, 0};
  for (int s = 0; s < 120; ++s) ex.step(kDt, in);  // idle 2 s
  EXPECT_EQ(ex.bell(), 0.0f);
  EXPECT_EQ(ex.pipe_state(0).flames, 0);
  const int puffs_at_on = ex.pipe_state(0).puffs + ex.pipe_state(1).puffs;

  in.motor_on = true;
  float prev = 0;
  int steps_to_open = 0;
  for (int s = 0; s < 120; ++s) {  // boost 2 s
    ex.step(kDt, in);
    expect_alive_and_young(ex);
    EXPECT_GE(ex.bell(), prev);
    if (s == 0) {
      EXPECT_LT(ex.bell(), 0.05f);  // animated, not a swap
    }
    if (ex.bell() < 1.0f) ++steps_to_open;
    prev = ex.bell();
  }
  EXPECT_NEAR(steps_to_open * kDt, spec.bell_time, 2 * kDt);
  EXPECT_NEAR(ex.bell_at(0, 1.0f), 1 + spec.bell_flare, 1e-5f);
  EXPECT_EQ(ex.bell_at(0, 0.3f), 1.0f);  // below bell_start
  EXPECT_GT(ex.bell_at(0, 0.7f), 1.0f);
  EXPECT_LT(ex.bell_at(0, 0.7f), ex.bell_at(0, 0.9f));
  EXPECT_GT(ex.flame_count(), 0);
  EXPECT_GT(ex.pipe_state(0).flames, spec.flame_rate * 1.5);  // most of 60/s over 2 s
  // No new puffs start while boosting (one already in the pipe may still leave).
  EXPECT_LE(ex.pipe_state(0).puffs + ex.pipe_state(1).puffs, puffs_at_on + 2);
  // Flames live shorter than smoke and fly in the cone, yellower toward the axis.
  const glm::vec3 axis = ex.pipe_axis(0);
  for (const Particle& q : ex.particles()) {
    if (q.kind != ParticleKind::kFlame) continue;
    EXPECT_LE(q.lifetime, spec.flame_lifetime);
    const float angle =
        std::acos(std::clamp(glm::dot(glm::normalize(q.velocity), axis), -1.0f, 1.0f));
    EXPECT_LE(angle, spec.flame_cone + 1e-3f);
    const glm::vec3 expected =
        spec.flame_core + (spec.flame_edge - spec.flame_core) * (angle / spec.flame_cone);
    EXPECT_NEAR(q.color.g, expected.g, 2e-3f);
  }

  const long long flames_at_off = ex.pipe_state(0).flames + ex.pipe_state(1).flames;
  in.motor_on = false;
  bool closing_seen = false;
  int resumed_after = -1;
  for (int s = 0; s < 180; ++s) {  // idle 3 s
    ex.step(kDt, in);
    expect_alive_and_young(ex);
    if (ex.bell() > 0.0f && ex.bell() < 1.0f) closing_seen = true;
    if ((s + 1) * kDt > spec.flame_lifetime + kDt) {
      EXPECT_EQ(ex.flame_count(), 0);
    }
    if (resumed_after < 0 && ex.pipe_state(0).puffs + ex.pipe_state(1).puffs > puffs_at_on + 2)
      resumed_after = s;
  }
  EXPECT_TRUE(closing_seen);
  EXPECT_EQ(ex.bell(), 0.0f);
  EXPECT_EQ(ex.pipe_state(0).flames + ex.pipe_state(1).flames, flames_at_off);  // none while off
  ASSERT_GE(resumed_after, 0);                                                  // smoke resumes
  EXPECT_LE(resumed_after * kDt, spec.smoke_period + 1.0 / spec.bulge_speed + 0.2);
}

TEST(Exhaust, ParticlesLiveInWorldSpaceAndLeaveFromTheCurrentMouth) {
  Exhaust ex{ExhaustSpec{}};
  ExhaustInputs in;
  in.house_position = {0, 5, 0};
  in.house_velocity = {2, 0, 0};
  for (int s = 0; s < 40; ++s) ex.step(kDt, in);  // pipe 0's first puff has left
  ASSERT_GT(ex.smoke_count(), 0);
  const glm::vec3 old_mouth = ex.pipe_mouth(0);
  double vx = 0;
  for (const Particle& q : ex.particles()) vx += q.velocity.x / ex.particles().size();
  EXPECT_NEAR(vx, 2.0 * std::exp(-1.5 * 0.05), 0.3);  // inherited, relaxing toward rising smoke
  in.house_position = {30, 5, 0};                     // the house jumps away
  in.motor_on = true;
  for (int s = 0; s < 6; ++s) ex.step(kDt, in);  // flames start at a third of their rate
  EXPECT_EQ(ex.pipe_mouth(0), glm::vec3(30, 5, 0) + ex.spec().pipes[0].base +
                                  ex.spec().pipes[0].length * ex.pipe_axis(0));
  int near_old = 0, near_new = 0;
  for (const Particle& q : ex.particles()) {
    if (glm::length(q.position - old_mouth) < 1.0f) ++near_old;
    if (q.kind == ParticleKind::kFlame && glm::length(q.position - ex.pipe_mouth(q.pipe)) < 0.5f)
      ++near_new;
  }
  EXPECT_GE(near_old, ex.spec().smoke_per_puff);  // the smoke stayed where it was
  EXPECT_GT(near_new, 0);                         // flames leave the new mouth
}

TEST(Exhaust, SameSeedSameHash) {
  auto run = [](uint64_t seed) {
    ExhaustSpec spec;
    spec.seed = seed;
    Exhaust ex(spec);
    ExhaustInputs in;
    for (int s = 0; s < 300; ++s) {
      in.motor_on = s > 100 && s < 200;
      in.house_position = {0.01f * s, 3, 0};
      ex.step(kDt, in);
    }
    return ex.state_hash();
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(BillboardSorter, BackToFrontForTheCamera) {
  Rng rng(4);
  std::vector<Billboard> in(500);
  for (auto& b : in) b.position = {rng.uniform(-5, 5), rng.uniform(0, 5), rng.uniform(-5, 5)};
  in[10].position = in[20].position;  // a tie keeps its order
  in[10].size = 1;
  in[20].size = 2;
  const glm::vec3 eye(3, 2, 12);
  BillboardSorter sorter;
  std::vector<Billboard> out;
  sorter.sort_back_to_front(in, eye, out);
  ASSERT_EQ(out.size(), in.size());
  for (size_t k = 1; k < out.size(); ++k)
    EXPECT_GE(glm::length(out[k - 1].position - eye), glm::length(out[k].position - eye) - 1e-5f);
  for (size_t k = 0; k + 1 < out.size(); ++k)
    if (out[k].position == in[10].position) {
      EXPECT_EQ(out[k].size, 1);
      EXPECT_EQ(out[k + 1].size, 2);
      break;
    }
  std::vector<Billboard> again = in;
  sorter.sort_back_to_front(again, eye);
  for (size_t k = 0; k < out.size(); ++k) EXPECT_EQ(again[k].position, out[k].position);
}

}  // namespace
}  // namespace lahaut::anim
