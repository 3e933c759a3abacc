// Simulation::hand_over_snapshots (what keeps the Python module's numpy views valid): the caller
// gets the very buffers the simulation held, with their contents, and the simulation goes on
// with equal snapshots of its own and the same run, bit for bit.
#include <gtest/gtest.h>

#include "physics/scene_toml.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace lahaut;

SceneSpec seed_with_birds() {
  SceneSpec s = resolve_scene("seed");
  s.balloons.count = 8;
  s.birds.count = 6;
  return s;
}

class HandOver : public ::testing::TestWithParam<std::string> {};

TEST_P(HandOver, TheCallerKeepsTheBuffersAndTheRunGoesOnTheSame) {
  Simulation sim(seed_with_birds(), GetParam()), reference(seed_with_birds(), GetParam());
  for (int i = 0; i < 20; ++i) sim.step(), reference.step();
  const BalloonView* balloons = sim.snapshot().balloons.data();
  const glm::vec3* curtain = sim.snapshot().curtains.at(0).points.data();
  const AnimBird* birds = sim.anim_snapshot().birds.data();
  const glm::vec3 first = balloons[0].position;

  WorldSnapshot world;
  AnimSnapshot anim;
  sim.hand_over_snapshots(world, anim);
  EXPECT_EQ(world.balloons.data(), balloons);  // the same memory, now the caller's
  EXPECT_EQ(world.curtains.at(0).points.data(), curtain);
  EXPECT_EQ(anim.birds.data(), birds);
  EXPECT_NE(sim.snapshot().balloons.data(), balloons);  // the simulation's own, anew
  ASSERT_EQ(sim.snapshot().balloons.size(), world.balloons.size());
  EXPECT_EQ(sim.snapshot().balloons[0].position, first);
  EXPECT_EQ(sim.snapshot().house_position, world.house_position);
  ASSERT_EQ(sim.anim_snapshot().birds.size(), 6u);
  EXPECT_EQ(sim.anim_snapshot().birds[0].position, anim.birds[0].position);

  sim.add_balloons(4), reference.add_balloons(4);
  for (int i = 0; i < 20; ++i) sim.step(), reference.step();
  EXPECT_EQ(world.balloons[0].position, first);  // held buffers keep their step
  EXPECT_EQ(sim.state_hash(), reference.state_hash());
  EXPECT_EQ(sim.snapshot().balloons.size(), 12u);
}

TEST_P(HandOver, VelocitiesAreInTheSnapshots) {
  Simulation sim(seed_with_birds(), GetParam());
  for (int i = 0; i < 30; ++i) sim.step();
  // The balloons rise with the house: each has a velocity, upward on the whole.
  double vy = 0.0;
  for (const BalloonView& b : sim.snapshot().balloons) vy += b.velocity.y;
  EXPECT_GT(vy, 0.0);
  for (const AnimBird& b : sim.anim_snapshot().birds) EXPECT_GT(glm::length(b.velocity), 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Backends, HandOver, ::testing::ValuesIn(backend_names()));

}  // namespace
