// Simulation::save_state / restore_state and the run's maxima: a state saved on one backend
// and restored after a switch to the other comes back on its own backend and continues bit for
// bit; the maxima are kept at every step, so advancing many steps at once misses none.
#include <gtest/gtest.h>

#include <algorithm>

#include "physics/scene_toml.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace lahaut;

SceneSpec small_up() {
  SceneSpec s = resolve_scene("up");
  s.balloons.count = 60;
  return s;
}

TEST(SimulationState, RestoreAfterABackendSwitchComesBackOnItsBackend) {
  Simulation sim(small_up(), "bullet");
  sim.add_balloons(3);
  for (int i = 0; i < 40; ++i) sim.step();
  const std::vector<uint8_t> saved = sim.save_state();
  const uint64_t at_save = sim.backend().state_hash();
  sim.set_thrust({1.0, 0.0, 0.0});
  for (int i = 0; i < 40; ++i) sim.step();
  const uint64_t later = sim.backend().state_hash();

  sim.set_backend("custom");
  sim.step();
  sim.restore_state(saved);
  EXPECT_EQ(sim.backend_name(), "bullet");
  EXPECT_EQ(sim.steps(), 40);
  EXPECT_EQ(sim.backend().state_hash(), at_save);
  sim.set_thrust({1.0, 0.0, 0.0});
  for (int i = 0; i < 40; ++i) sim.step();
  EXPECT_EQ(sim.backend().state_hash(), later);
}

TEST(SimulationState, LiveParametersAndQueuedControlsAreKept) {
  Simulation a(small_up(), "custom");
  for (int i = 0; i < 20; ++i) a.step();
  SceneSpec live = a.spec();
  live.balloons.lift *= 2.0;
  a.apply_live_params(live);
  a.add_balloons(2);  // queued, not yet stepped
  Simulation b(resolve_scene("seed"), "bullet");
  b.restore_state(a.save_state());
  EXPECT_EQ(b.spec().balloons.lift, live.balloons.lift);
  EXPECT_EQ(b.controls().add_balloons, 2);
  for (int i = 0; i < 30; ++i) a.step(), b.step();
  EXPECT_EQ(a.backend().state_hash(), b.backend().state_hash());
  EXPECT_EQ(a.stats().balloons_attached, b.stats().balloons_attached);
}

// The flock's and the exhaust's parameters are scene keys, so a saved state carries them (the
// birds themselves start again) and the state hash covers them.
TEST(SimulationState, FlockAndExhaustParametersAreInTheStateAndItsHash) {
  Simulation a(resolve_scene("seed"), "custom");
  SceneSpec live = a.spec();
  live.flock.cohesion = 0.7f;
  live.flock.steer_to_avoid = false;
  live.exhaust.flame_cone = 0.6f;
  const uint64_t before = a.state_hash();
  a.apply_live_params(live);
  EXPECT_EQ(a.anim_spec().flock.cohesion, 0.7f);
  EXPECT_NE(a.state_hash(), before);  // the same physics, another flock
  for (int i = 0; i < 10; ++i) a.step();
  Simulation b(resolve_scene("seed"), "custom");
  b.restore_state(a.save_state());
  EXPECT_EQ(b.anim_spec().flock.cohesion, 0.7f);
  EXPECT_FALSE(b.anim_spec().flock.steer_to_avoid);
  EXPECT_FALSE(b.anim().flock().spec().steer_to_avoid);
  EXPECT_EQ(b.anim_spec().exhaust.flame_cone, 0.6f);
  EXPECT_EQ(b.state_hash(), a.state_hash());
}

TEST(SimulationState, MaximaCoverEveryStepNotOnlyTheLastOfAFrame) {
  // The same run twice: one looked at after every step, one advanced 10 steps per "frame".
  Simulation each(small_up(), "custom"), frames(small_up(), "custom");
  each.add_balloons(5), frames.add_balloons(5);
  double stretch = 0.0, penetration = 0.0;
  for (int i = 0; i < 120; ++i) {
    each.step();
    stretch = std::max(stretch, each.stats().max_string_stretch);
    penetration = std::max(penetration, each.stats().max_penetration);
  }
  for (int f = 0; f < 12; ++f) frames.advance(10 * frames.spec().dt + 1e-12, 1.0, 10);
  ASSERT_EQ(frames.steps(), 120);
  EXPECT_EQ(frames.maxima().string_stretch, stretch);
  EXPECT_EQ(frames.maxima().penetration, penetration);
  EXPECT_GT(penetration, 0.0);
  frames.reset();
  EXPECT_EQ(frames.maxima().penetration, 0.0);
}

}  // namespace
