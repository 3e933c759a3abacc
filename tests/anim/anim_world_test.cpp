// AnimWorld steps the flock and the exhaust from a WorldSnapshot: house pose, balloons, thrust.
#include "anim/anim_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rng.hpp"

namespace lahaut::anim {
namespace {

WorldSnapshot snapshot_at(double t, bool thrust) {
  WorldSnapshot s;
  s.clear();
  s.time = t;
  s.house_position = {static_cast<float>(0.5 * t), 2.2f, 0};
  s.house_velocity = {0.5f, 0, 0};
  s.house_size = {4.4f, 2.4f, 3.0f};
  s.thrust = thrust ? glm::vec3(0.4f, 0, 0) : glm::vec3(0.0f);
  Rng rng(1);
  for (int i = 0; i < 12; ++i) {
    BalloonView b{};
    b.position = s.house_position +
                 glm::vec3(rng.uniform(-1.5, 1.5), rng.uniform(6, 8), rng.uniform(-1.5, 1.5));
    b.orientation = glm::angleAxis(static_cast<float>(rng.uniform(-0.3, 0.3)), glm::vec3(1, 0, 0));
    b.radius = 0.3f;
    b.small_radius = 0.25f;
    b.offset = 0.22f;
    b.color = {1, 0, 0};
    b.attached = true;
    s.balloons.push_back(b);
  }
  return s;
}

TEST(AnimWorld, BalloonSpheresEncloseBothColliderSpheres) {
  const WorldSnapshot snap = snapshot_at(0, false);
  std::vector<Sphere> spheres;
  balloon_spheres(snap, spheres);
  ASSERT_EQ(spheres.size(), snap.balloons.size());
  for (size_t i = 0; i < spheres.size(); ++i) {
    const BalloonView& b = snap.balloons[i];
    const glm::vec3 axis = b.orientation * glm::vec3(0, 1, 0);
    const glm::vec3 small = b.position - b.offset * axis;
    EXPECT_LE(glm::length(b.position - spheres[i].centre) + b.radius, spheres[i].radius + 1e-5f);
    EXPECT_LE(glm::length(small - spheres[i].centre) + b.small_radius, spheres[i].radius + 1e-5f);
    // and not much bigger: the two spheres span radius + offset + small_radius along the axis
    EXPECT_NEAR(spheres[i].radius, 0.5f * (b.radius + b.offset + b.small_radius), 1e-5f);
  }
}

TEST(AnimWorld, StepsFlockAndExhaustAndTheMotorFollowsThrust) {
  AnimSpec spec;
  AnimWorld world(spec, 0.0f);
  EXPECT_TRUE(world.has_birds());
  const double dt = 1.0 / 60.0;
  for (int s = 0; s < 240; ++s) {
    const bool thrust = s >= 120 && s < 180;
    world.step(dt, snapshot_at((s + 1) * dt, thrust));
    EXPECT_EQ(world.exhaust().motor_on(), thrust);
  }
  EXPECT_NEAR(world.time(), 4.0, 1e-9);
  EXPECT_NEAR(world.flock().time(), 4.0, 1e-4);
  EXPECT_GT(world.exhaust().pipe_state(0).flames, 0);
  EXPECT_GT(world.exhaust().pipe_state(0).puffs, 0);
  const FlockFigures f = world.flock_figures();
  EXPECT_EQ(f.birds, spec.flock.count);
  EXPECT_EQ(f.birds_below_ground, 0);
  EXPECT_EQ(f.birds_inside_house, 0);
  EXPECT_GT(f.min_bird_distance, 0.0);
  // The pipes follow the house.
  const glm::vec3 house = snapshot_at(4.0, false).house_position;
  EXPECT_NEAR(glm::length(world.exhaust().pipe_base(0) - (house + spec.exhaust.pipes[0].base)),
              0.0f, 1e-5f);
}

TEST(AnimWorld, SameSeedSameHashNoBirdsWhenCountIsZero) {
  auto run = [](uint64_t seed, int birds) {
    AnimSpec spec;
    spec.flock.seed = seed;
    spec.flock.count = birds;
    AnimWorld world(spec);
    for (int s = 0; s < 120; ++s) world.step(1.0 / 60.0, snapshot_at(s / 60.0, s > 60));
    return std::pair(world.state_hash(), world.has_birds());
  };
  EXPECT_EQ(run(1, 20), run(1, 20));
  EXPECT_NE(run(1, 20).first, run(2, 20).first);
  EXPECT_FALSE(run(1, 0).second);
  AnimSpec spec;
  spec.flock.count = 0;
  AnimWorld world(spec);
  world.step(1.0 / 60.0, snapshot_at(0, false));
  EXPECT_EQ(world.flock_figures().birds, 0);
}

}  // namespace
}  // namespace lahaut::anim
