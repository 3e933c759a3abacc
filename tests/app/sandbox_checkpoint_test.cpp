// The sandbox's checkpoints without a window: the state the divergence dialog's "Undo last
// change" goes back to (the parameters before the change, the world from just before it), one
// drag being one change, and the Checkpoint section's save and restore on both backends. The
// GL-free sandbox sources are compiled in here.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/sandbox/actions.cpp"
#include "app/sandbox/checkpoint.cpp"
#include "physics/scene_toml.hpp"
#include "physics/backend.hpp"

namespace {

using namespace lahaut;
using namespace lahaut::sandbox;

void run(SandboxState& s, int steps) {
  for (int i = 0; i < steps; ++i) s.sim->step();
}

TEST(SandboxCheckpoint, UndoGoesBackToTheParametersAndTheWorldBeforeTheChange) {
  SandboxState s;
  init_state(s, resolve_scene("seed"), "custom", "seed");
  run(s, 30);
  const uint64_t before_hash = s.sim->backend().state_hash();
  const double stiffness = s.sim->spec().curtains.stiffness;
  s.tunables.scene.curtains.stiffness = 1e6;  // the slider pushed far too far
  apply_tunables(s);
  run(s, 5);
  ASSERT_TRUE(s.sim->diverged());
  ASSERT_TRUE(s.before_change.valid());
  ASSERT_TRUE(restore_checkpoint(s, s.before_change));
  EXPECT_FALSE(s.sim->diverged());
  EXPECT_EQ(s.sim->spec().curtains.stiffness, stiffness);
  EXPECT_EQ(s.tunables.scene.curtains.stiffness, stiffness);
  EXPECT_EQ(s.sim->steps(), 30);
  EXPECT_EQ(s.sim->backend().state_hash(), before_hash);
  run(s, 30);
  EXPECT_FALSE(s.sim->diverged());
}

TEST(SandboxCheckpoint, OneDragIsOneChange) {
  SandboxState s;
  init_state(s, resolve_scene("seed"), "custom", "seed");
  const double lift = s.sim->spec().balloons.lift;
  for (int k = 1; k <= 5; ++k) {  // a drag: five values, steps between, the item held
    s.tunables.scene.balloons.lift = lift * (1.0 + 0.1 * k);
    apply_tunables(s);
    run(s, 3);
  }
  EXPECT_EQ(s.before_change.tunables.scene.balloons.lift, lift);
  EXPECT_DOUBLE_EQ(s.before_change.time, 0.0);
  s.editing = false;  // released (draw_panels notices no item is held)
  s.tunables.scene.balloons.lift = lift;
  apply_tunables(s);
  EXPECT_EQ(s.before_change.tunables.scene.balloons.lift, lift * 1.5);
  EXPECT_EQ(s.before_change.time, s.sim->time());
}

class SandboxCheckpointBackends : public testing::TestWithParam<std::string> {};

TEST_P(SandboxCheckpointBackends, SaveThenRestoreContinuesAsFromTheSave) {
  SceneSpec up = resolve_scene("up");
  up.balloons.count = 60;
  SandboxState s;
  init_state(s, up, GetParam(), "up");
  s.sim->add_balloons(4);
  run(s, 20);
  s.checkpoint = take_checkpoint(s);
  const WorldState at_checkpoint = s.sim->world_state();
  run(s, 40);
  const uint64_t later = s.sim->backend().state_hash();
  const WorldState later_world = s.sim->world_state();
  s.sim->release_balloons(10);
  run(s, 10);
  ASSERT_TRUE(restore_checkpoint(s, s.checkpoint));
  EXPECT_EQ(s.sim->steps(), 20);
  EXPECT_DOUBLE_EQ(s.sim->time(), s.checkpoint.time);
  // A hot swap's bound: 1% of the smallest sphere's radius.
  double smallest = 1e9;
  for (const BalloonState& b : at_checkpoint.balloons) smallest = std::min(smallest, b.small_radius);
  const double bound = 0.01 * smallest;
  if (s.sim->backend().restore_replays()) {
    // Restored at once by building the world from its state: where it was, within the bound.
    ASSERT_TRUE(s.checkpoint.world.has_value());
    EXPECT_LE(state_jump(at_checkpoint, s.sim->world_state()).max(), bound);
  } else {
    EXPECT_FALSE(s.checkpoint.world.has_value());  // the exact restore is a copy: it is used
    EXPECT_EQ(state_jump(at_checkpoint, s.sim->world_state()).max(), 0.0);
  }
  run(s, 40);
  if (s.sim->backend().restore_replays()) {
    EXPECT_LE(state_jump(later_world, s.sim->world_state()).max(), bound);  // goes on as it went
  } else {
    EXPECT_EQ(s.sim->backend().state_hash(), later);  // bit for bit
  }
}

INSTANTIATE_TEST_SUITE_P(BothBackends, SandboxCheckpointBackends, testing::ValuesIn(lahaut::backend_names()));

}  // namespace
