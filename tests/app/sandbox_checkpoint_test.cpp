// The sandbox's checkpoints without a window: the state the divergence dialog's "Undo last
// change" goes back to (the parameters before the change, the world from just before it), one
// drag being one change, and the Checkpoint section's save and restore on both backends. The
// GL-free sandbox sources are compiled in here.
#include <gtest/gtest.h>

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
  run(s, 40);
  const uint64_t later = s.sim->backend().state_hash();
  s.sim->release_balloons(10);
  run(s, 10);
  ASSERT_TRUE(restore_checkpoint(s, s.checkpoint));
  EXPECT_EQ(s.sim->steps(), 20);
  run(s, 40);
  EXPECT_EQ(s.sim->backend().state_hash(), later);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, SandboxCheckpointBackends, testing::ValuesIn(lahaut::backend_names()));

}  // namespace
