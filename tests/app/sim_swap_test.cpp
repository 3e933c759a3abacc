// The hot swap through the Simulation and the sandbox (Tab, the backend buttons): the run goes on
// across the switch (its time, steps, step records and maxima, the held thrust, the flock), the
// house's altitude trace has no step at the switch, a saved state after a swap restores bit for
// bit, Backspace still starts again from t = 0, and a swap while diverged is refused with one
// line (an exception from the API, the status line in the sandbox) and changes nothing. The
// GL-free sandbox sources are compiled in here, as in sandbox_checkpoint_test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/sandbox/actions.cpp"
#include "app/sandbox/checkpoint.cpp"
#include "app/sandbox/compare_view.cpp"
#include "physics/backend.hpp"
#include "physics/scene_toml.hpp"

namespace {

using namespace lahaut;
using namespace lahaut::sandbox;

// `up` at a test's size, with a house as much lighter as its canopy (the same climb: the tethers
// lift it).
SceneSpec small_up() {
  SceneSpec s = resolve_scene("up");
  s.house.mass *= 80.0 / s.balloons.count;
  s.house.drag *= 80.0 / s.balloons.count;
  s.balloons.count = 80;
  return s;
}

void run(Simulation& sim, int steps) {
  for (int i = 0; i < steps; ++i) sim.step();
}

// Diverges a seed world (its lift model is the seed's formula) on either backend: the lift slider
// pushed far too far shoots the house off beyond any speed a backend takes for sound.
void diverge(Simulation& sim) {
  SceneSpec live = sim.spec();
  live.balloons.lift = 1e6;
  sim.apply_live_params(live);
  for (int i = 0; i < 10 && !sim.diverged(); ++i) sim.step();
}

class SimulationSwap : public testing::TestWithParam<std::string> {};

TEST_P(SimulationSwap, TheRunGoesOnAcrossTheSwitch) {
  const std::string from = GetParam(), to = other_backend(from);
  Simulation sim(small_up(), from);
  sim.set_thrust({1.0, 0.0, 0.0});
  run(sim, 90);  // climbing
  const double t = sim.time();
  const size_t records = sim.step_ms().size();
  const double stretch = sim.maxima().string_stretch;
  const AnimSnapshot birds = sim.anim_snapshot();
  const glm::vec3 house = sim.snapshot().house_position;
  const float r = sim.snapshot().balloons.front().small_radius;

  sim.switch_backend(to);
  EXPECT_EQ(sim.backend_name(), to);
  EXPECT_EQ(sim.steps(), 90);
  EXPECT_DOUBLE_EQ(sim.time(), t);
  EXPECT_EQ(sim.step_ms().size(), records);
  EXPECT_EQ(sim.maxima().string_stretch, stretch);
  EXPECT_EQ(sim.controls().thrust.x, 1.0);  // the motor is still held
  EXPECT_LE(glm::length(sim.snapshot().house_position - house), 0.01f * r);
  ASSERT_EQ(sim.anim_snapshot().birds.size(), birds.birds.size());
  for (size_t i = 0; i < birds.birds.size(); ++i)  // the flock is not started again
    EXPECT_EQ(sim.anim_snapshot().birds[i].position, birds.birds[i].position);

  run(sim, 30);
  EXPECT_EQ(sim.steps(), 120);
  EXPECT_NEAR(sim.time(), t + 30 * sim.spec().dt, 1e-9);
  EXPECT_EQ(sim.step_ms().size(), records + 30);
  EXPECT_GT(sim.snapshot().house_position.y, house.y) << "the house stopped climbing";

  // Backspace: the scene from its start, on the backend it runs on now.
  sim.reset();
  EXPECT_EQ(sim.backend_name(), to);
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_EQ(sim.time(), 0.0);
}

// The altitude trace the stats plot draws: the step across the switch is like its neighbours
// (the two backends' accelerations differ, their positions at the switch do not).
TEST_P(SimulationSwap, TheAltitudeTraceHasNoStepAtTheSwitch) {
  const std::string from = GetParam();
  Simulation sim(small_up(), from);
  std::vector<double> y;
  for (int i = 0; i < 120; ++i) {
    if (i == 60) sim.switch_backend(other_backend(from));
    sim.step();
    y.push_back(sim.snapshot().house_position.y);
  }
  double largest_before = 0.0;
  for (int i = 40; i < 59; ++i) largest_before = std::max(largest_before, std::abs(y[i + 1] - y[i]));
  const double across = std::abs(y[60] - y[59]);
  EXPECT_GT(largest_before, 0.0) << "the house is not climbing";
  EXPECT_LE(across, 1.5 * largest_before + 1e-4) << "a step in the altitude at the switch";
  RecordProperty("step_before", std::to_string(largest_before));
  RecordProperty("step_across", std::to_string(across));
}

TEST_P(SimulationSwap, AStateSavedAfterASwapRestoresBitForBit) {
  const std::string from = GetParam();
  Simulation sim(small_up(), from);
  run(sim, 100);
  sim.switch_backend(other_backend(from));
  run(sim, 20);
  const std::vector<uint8_t> saved = sim.save_state();
  const uint64_t at = sim.state_hash();
  run(sim, 30);
  const uint64_t later = sim.state_hash();
  Simulation fresh(small_up(), from);
  fresh.restore_state(saved);
  EXPECT_EQ(fresh.backend_name(), other_backend(from));
  EXPECT_EQ(fresh.state_hash(), at);
  run(fresh, 30);
  EXPECT_EQ(fresh.state_hash(), later);
}

TEST_P(SimulationSwap, ASwapWhileDivergedIsRefusedWithOneLine) {
  const std::string from = GetParam();
  Simulation sim(resolve_scene("seed"), from);
  run(sim, 30);
  diverge(sim);
  ASSERT_TRUE(sim.diverged());
  const uint64_t before = sim.state_hash();
  try {
    sim.switch_backend(other_backend(from));
    ADD_FAILURE() << "a diverged world was swapped";
  } catch (const SwapError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("diverged"), std::string::npos) << what;
    EXPECT_NE(what.find(other_backend(from)), std::string::npos) << what;
  }
  EXPECT_EQ(sim.backend_name(), from);
  EXPECT_EQ(sim.state_hash(), before);
  EXPECT_THROW(sim.switch_backend("no-such-backend"), std::invalid_argument);
  EXPECT_EQ(sim.backend_name(), from);
  sim.reset();  // Backspace still starts it again
  EXPECT_FALSE(sim.diverged());
  sim.switch_backend(other_backend(from));
  EXPECT_EQ(sim.backend_name(), other_backend(from));
}

INSTANTIATE_TEST_SUITE_P(BothBackends, SimulationSwap, testing::Values("custom", "bullet"));

TEST(SandboxSwap, TabCarriesTheFlightOverAndBackspaceResets) {
  SandboxState s;
  init_state(s, small_up(), "custom", "up");
  for (int i = 0; i < 90; ++i) s.sim->step();
  s.history.tick(1.0, {0, 0, 0, 0, s.sim->snapshot().house_position.y, 0, 0, 0});
  const Simulation* running = s.sim.get();
  perform(s, Action::kSwitchBackend);
  EXPECT_EQ(s.sim.get(), running);
  EXPECT_EQ(s.sim->backend_name(), "bullet");
  EXPECT_EQ(s.sim->steps(), 90);
  EXPECT_EQ(s.history.series[StatsHistory::kAltitude].size(), 1u) << "the plot keeps its trace";
  EXPECT_NE(s.status.find("switched to bullet"), std::string::npos) << s.status;
  perform(s, Action::kSwitchBackend);
  EXPECT_EQ(s.sim->backend_name(), "custom");
  EXPECT_EQ(s.sim->steps(), 90);
  perform(s, Action::kReset);
  EXPECT_EQ(s.sim->steps(), 0);
  EXPECT_EQ(s.sim->backend_name(), "custom");
}

// With the comparison on, Tab swaps both: each flight goes on, on the backend the other left.
TEST(SandboxSwap, TheCompareTwinSwapsToo) {
  Simulation sim(small_up(), "custom");
  CompareTwin twin;
  for (int i = 0; i < 30; ++i) {
    twin.follow(sim);
    sim.step();
    twin.step(1);
  }
  ASSERT_EQ(twin.sim()->backend_name(), "bullet");
  const double twin_y = twin.sim()->snapshot().house_position.y;
  sim.switch_backend("bullet");
  twin.follow(sim);
  EXPECT_EQ(twin.sim()->backend_name(), "custom");
  EXPECT_EQ(twin.sim()->steps(), 30) << "the twin was rebuilt instead of swapped";
  EXPECT_EQ(twin.sim()->snapshot().house_position.y, twin_y);
}

TEST(SandboxSwap, ASwapWhileDivergedIsAStatusLineAndTheWorldStays) {
  SandboxState s;
  init_state(s, resolve_scene("seed"), "custom", "seed");
  for (int i = 0; i < 30; ++i) s.sim->step();
  diverge(*s.sim);
  ASSERT_TRUE(s.sim->diverged());
  switch_backend(s, "bullet");
  EXPECT_EQ(s.sim->backend_name(), "custom");
  EXPECT_TRUE(s.sim->diverged());
  EXPECT_EQ(s.status.find('\n'), std::string::npos) << s.status;
  EXPECT_EQ(s.status.rfind("cannot switch to bullet", 0), 0u) << s.status;
  RecordProperty("status_line", s.status);
}

}  // namespace
