// Each flock force against its formula, on hand-placed birds, as the flock's step computes it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "anim/boid_forces.hpp"
#include "anim/canopy_bound.hpp"
#include "anim/flock.hpp"
#include "rng.hpp"

namespace lahaut::anim {
namespace {

void expect_vec(const glm::vec3& a, const glm::vec3& b, float tol = 1e-4f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// Four birds: b1 close to b0 (d = 2 < delta = 3), b2 in b0's far band (d = 4.5), b3 out of reach.
class FourBirds : public ::testing::Test {
 protected:
  void SetUp() override {
    spec.count = 4;
    spec.steer_to_avoid = false;
    flock.reset(spec);
    flock.set_bird(0, {0, 10, 0}, {3, 0, 0});
    flock.set_bird(1, {2, 10, 0}, {0, 3, 0});
    flock.set_bird(2, {0, 10, 4.5f}, {0, 0, 4});
    flock.set_bird(3, {20, 10, 0}, {-3, 0, 0});
    in.house_position = {0, 5, 0};  // anchor (0, 6.2, 0), 3.8 below b0
    in.house_velocity = {1, 0, 0.5f};
    in.house_size = {4.4f, 2.4f, 3.0f};
    in.ground_height = 0;
  }
  FlockSpec spec;
  Flock flock;
  FlockInputs in;
};

TEST_F(FourBirds, CohesionPullsTowardTheRealCentreNotTheOrigin) {
  const ForceBreakdown f = flock.forces_on(0, in);
  // centre = ((0 + 2 + 0 + 20) / 4, 10, 4.5 / 4) = (5.5, 10, 1.125); 0.2 (c - p).
  expect_vec(f.cohesion, {1.1f, 0.0f, 0.225f});
  EXPECT_EQ(f.cohesion.y, 0.0f);  // the original's bug pulled toward the origin: (0, -2, 0)
}

TEST_F(FourBirds, SeparationIsASpringFromCloseNeighboursOnly) {
  const ForceBreakdown f = flock.forces_on(0, in);
  // Only b1 is closer than delta: lambda (delta - d) away = 2 * (3 - 2) * (-1, 0, 0).
  expect_vec(f.separation, {-2.0f, 0.0f, 0.0f});
  // b2 (4.5 away) weighs for alignment; b3 (20 away) is out of reach.
  EXPECT_EQ(f.neighbours, 2);
}

TEST_F(FourBirds, AlignmentTowardWeightedMeanVelocity) {
  const ForceBreakdown f = flock.forces_on(0, in);
  // w(b1) = 1, w(b2) = 0.25 * (1 - smoothstep((4.5 - 3) / (6 - 3))) = 0.125.
  // sum w (v_j - v) = (-3, 3, 0) + 0.125 (-3, 0, 4) = (-3.375, 3, 0.5); / 1.125; * 0.5.
  expect_vec(f.alignment, {-1.5f, 4.0f / 3.0f, 2.0f / 9.0f});
}

TEST_F(FourBirds, HouseAttractionRepulsionFollowsTheProfile) {
  const ForceBreakdown f = flock.forces_on(0, in);
  const float x = 3.8f / 6.0f;
  const float g = std::log(x) + x * x;  // -0.0557: closer than 0.653 dc, repulsive
  EXPECT_LT(g, 0.0f);
  expect_vec(f.house, {0.0f, g * -1.0f, 0.0f});  // g * u, u = (0, -1, 0) toward the house
  EXPECT_GT(f.house.y, 0.0f);                    // pushed away (up)
  // Farther, attractive, growing as (d/dc)^2.
  flock.set_bird(0, {0, 6.2f, 18}, {3, 0, 0});
  const ForceBreakdown far = flock.forces_on(0, in);
  expect_vec(far.house, {0, 0, -(std::log(3.0f) + 9.0f)});
  EXPECT_NEAR(boids::house_profile(boids::kHouseProfileZero * 6.0f, 6.0f), 0.0f, 1e-6f);
  EXPECT_GT(boids::house_profile(5.0f, 6.0f), 0.0f);  // attractive already before dc
}

TEST_F(FourBirds, HouseAlignmentAndGround) {
  const ForceBreakdown f = flock.forces_on(0, in);
  expect_vec(f.house_alignment, 0.5f * (glm::vec3(1, 0, 0.5f) - glm::vec3(3, 0, 0)));
  expect_vec(f.ground, {0.0f, 1.0f / 10.0f, 0.0f});  // lambda / height
  expect_vec(f.avoid, {0, 0, 0});                    // steer-to-avoid off
  flock.set_bird(0, {0, 0.05f, 0}, {3, 0, 0});
  expect_vec(flock.forces_on(0, in).ground, {0.0f, 10.0f, 0.0f});  // height clamped at 0.1
}

TEST_F(FourBirds, StepIntegratesTheSumOfTheForces) {
  const ForceBreakdown f = flock.forces_on(0, in);
  const float dt = 0.01f;
  const glm::vec3 v = glm::vec3(3, 0, 0) + dt * f.total();
  ASSERT_GT(glm::length(v), spec.min_speed);
  ASSERT_LT(glm::length(v), spec.max_speed);
  flock.step(dt, in);
  expect_vec(flock.velocities()[0], v, 1e-5f);
  expect_vec(flock.positions()[0], glm::vec3(0, 10, 0) + dt * v, 1e-5f);
}

TEST(BoidForces, NeighbourWeightIsOneThenFarWeightFadingSmoothly) {
  EXPECT_EQ(boids::neighbour_weight(1.0f, 3, 6, 0.25f), 1.0f);
  EXPECT_EQ(boids::neighbour_weight(3.0f, 3, 6, 0.25f), 1.0f);
  EXPECT_NEAR(boids::neighbour_weight(3.0001f, 3, 6, 0.25f), 0.25f, 1e-4f);
  EXPECT_NEAR(boids::neighbour_weight(4.5f, 3, 6, 0.25f), 0.125f, 1e-6f);
  EXPECT_EQ(boids::neighbour_weight(6.0f, 3, 6, 0.25f), 0.0f);
  float prev = 0.25f;
  for (float d = 3.01f; d < 6.0f; d += 0.01f) {
    const float w = boids::neighbour_weight(d, 3, 6, 0.25f);
    EXPECT_LE(w, prev + 1e-7f);
    EXPECT_LT(prev - w, 0.0031f);  // no jumps past delta
    prev = w;
  }
}

TEST(BoidForces, SpeedLimit) {
  expect_vec(boids::limit_speed({10, 0, 0}, 2.5f, 5), {5, 0, 0});
  expect_vec(boids::limit_speed({0, 1, 0}, 2.5f, 5), {0, 2.5f, 0});
  expect_vec(boids::limit_speed({0, 3, 4}, 2.5f, 5), {0, 3, 4});
  expect_vec(boids::limit_speed({0, 0, 0}, 2.5f, 5), {0, 0, 0});
}

// One bird (no flock forces) straight at the house, steer-to-avoid on.
TEST(SteerToAvoid, HeadOnAtTheHouseSteersSidewaysInsteadOfBraking) {
  FlockSpec spec;
  spec.count = 1;
  Flock flock(spec);
  FlockInputs in;
  in.house_size = {4.4f, 2.4f, 3.0f};  // box x in [-2.2, 2.2], y in [0, 2.4], z in [-1.5, 1.5]
  flock.set_bird(0, {0, 1.2f, 6}, {0, 0, -4});
  const ForceBreakdown f = flock.forces_on(0, in);
  // The inflated face (margin 0.6 + bird 0.15) is 3.75 ahead: urgency 1 - 3.75/6, times speed/max.
  const float expected = spec.avoid_weight * (1 - 3.75f / 6) * (4.0f / 5);
  EXPECT_NEAR(glm::length(f.avoid), expected, 1e-4f);
  EXPECT_NEAR(glm::dot(f.avoid, glm::vec3(0, 0, -1)), 0.0f, 1e-5f);  // across the flight
  // Attractive at d = dc: untouched by steering.
  expect_vec(f.house, {0, 0, -1});
}

TEST(SteerToAvoid, RepulsionKeepsOnlyItsPartAcrossTheFlight) {
  FlockSpec spec;
  spec.count = 1;
  FlockInputs in;
  in.house_size = {4.4f, 2.4f, 3.0f};
  const float g = std::log(0.5f) + 0.25f;  // d = 3: repulsive
  for (bool steer : {false, true}) {
    spec.steer_to_avoid = steer;
    Flock flock(spec);
    flock.set_bird(0, {0, 1.2f, 3}, {4, 0, 0});  // flying past the house
    const ForceBreakdown across = flock.forces_on(0, in);
    // Already across the flight; as a turn rate it scales with speed / max_speed.
    expect_vec(across.house, {0, 0, -g * (steer ? 0.8f : 1.0f)});
    flock.set_bird(0, {0, 1.2f, 3}, {0, 0, -4});  // flying at it
    const ForceBreakdown at = flock.forces_on(0, in);
    expect_vec(at.house,
               steer ? glm::vec3(0.0f) : glm::vec3(0, 0, -g));  // no push back when steering
    if (steer) {
      EXPECT_GT(glm::length(at.avoid), 0.0f);
    }
  }
}

TEST(SteerToAvoid, DivingTowardTheGroundPullsUpAcross) {
  FlockSpec spec;
  spec.count = 1;
  Flock flock(spec);
  FlockInputs in;  // no house body
  flock.set_bird(0, {0, 2, 0}, {0, -4, 0});
  const ForceBreakdown f = flock.forces_on(0, in);
  // Ground seen 1 above itself: 1 ahead. Straight down: the push goes sideways, never back up.
  EXPECT_NEAR(glm::length(f.avoid), spec.avoid_weight * (1 - 1.0f / 6) * 0.8f, 1e-4f);
  EXPECT_NEAR(f.avoid.y, 0.0f, 1e-5f);
  expect_vec(f.ground, {0, 0, 0});  // 1/h upward has no part across a vertical dive
  flock.set_bird(0, {0, 2, 0}, {4, -1, 0});
  const ForceBreakdown g = flock.forces_on(0, in);
  EXPECT_GT(g.avoid.y, 0.0f);  // a shallow dive pulls up
  EXPECT_NEAR(glm::dot(g.avoid, glm::normalize(glm::vec3(4, -1, 0))), 0.0f, 1e-5f);
}

TEST(Geometry, RayBoxAndSphere) {
  const Box b{{-1, -1, -1}, {1, 1, 1}};
  float t = -1;
  ASSERT_TRUE(ray_box({0, 0, -5}, {0, 0, 1}, b, 10, t));
  EXPECT_FLOAT_EQ(t, 4.0f);
  EXPECT_FALSE(ray_box({0, 0, -5}, {0, 0, 1}, b, 3, t));
  EXPECT_FALSE(ray_box({3, 0, -5}, {0, 0, 1}, b, 10, t));
  ASSERT_TRUE(ray_box({0.5f, 0, 0}, {1, 0, 0}, b, 10, t));
  EXPECT_EQ(t, 0.0f);
  const Sphere s{{0, 0, 0}, 1};
  ASSERT_TRUE(ray_sphere({0, 0, -5}, {0, 0, 1}, s, 10, t));
  EXPECT_NEAR(t, 4.0f, 1e-6f);
  EXPECT_FALSE(ray_sphere({0, 0, -5}, {0, 0, -1}, s, 10, t));
  EXPECT_FALSE(ray_sphere({0, 2, -5}, {0, 0, 1}, s, 10, t));
  ASSERT_TRUE(ray_sphere({0, 0.5f, 0}, {0, 0, 1}, s, 10, t));
  EXPECT_EQ(t, 0.0f);
}

TEST(Geometry, CanopyBoundIsConservative) {
  Rng rng(21);
  std::vector<Sphere> balloons;
  for (int i = 0; i < 300; ++i)
    balloons.push_back({{rng.uniform(-4, 4), rng.uniform(6, 9), rng.uniform(-4, 4)},
                        static_cast<float>(rng.uniform(0.28, 0.34))});
  CanopyBound canopy;
  canopy.build(balloons, 1.5f);
  EXPECT_LT(canopy.leaves().size(), balloons.size());  // coarser than the balloons
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::vec3 o(rng.uniform(-10, 10), rng.uniform(2, 13), rng.uniform(-10, 10));
    glm::vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    d = glm::normalize(d);
    float best = 6.0f;
    bool any = false;
    for (const Sphere& b : balloons) {
      float t;
      if (ray_sphere(o, d, b, best, t)) any = true, best = t;
    }
    float t;
    glm::vec3 c;
    const bool hit = canopy.ray(o, d, 6.0f, 0.0f, t, c);
    if (any) {
      ++hits;
      ASSERT_TRUE(hit);
      EXPECT_LE(t, best + 1e-4f);
    }
  }
  EXPECT_GT(hits, 50);
}

}  // namespace
}  // namespace lahaut::anim
