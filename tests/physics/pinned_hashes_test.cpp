// Pinned state hashes: the seed, up and curtain scenes flown on both backends through a fixed
// script (motor, adds, releases) must end in exactly these states. They guard against a change
// of behaviour nobody meant; what the physics must do is tested elsewhere (equilibria, bounds,
// energy), and determinism itself in state_restore_test and the *_determinism tests.
//
// Updating them: only when a change is meant to alter a backend's results (a solver fix, a new
// force, a scene's new numbers). Run
//   build/<dir>/tests/pinned_hashes_test
// and copy the "actual" hashes it prints into kPinned, and say in the commit message which change
// moved which hashes and why. A hash that moves when nothing was meant to change is a bug.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "backend.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

struct Pinned {
  const char* backend;
  const char* scene;
  int steps;
  uint64_t hash;
};

// Last updated (issue 15, the tethers lift the house): custom's three and Bullet's up re-pinned.
// Custom: balloon drag became explicit where h c / m <= 0.5 (BalloonSolver::kExplicitDrag), so
// that a balloon held still passes its whole lift on to its tether: every balloon's velocity moves
// (seed, up, and the three balloons the script adds to curtain). up: house.lift_model = "tethers"
// (the house is lifted by the tethers' pull, not the seed's formula), a house of mass 260, strings
// that weigh and a motor scaled with them. Bullet's seed and curtain do not move: the seed model's
// tether row and forces are what they were (the row's new type changes nothing in the solver).
// Before (issue 17, the count sweep): custom's three re-pinned when the split substeps of
// CustomBackend::crossing_split began to count attached balloons as well as free ones (no balloon
// moves more than 5% of the smallest radius per substep relative to the house): the scripts' motor
// swings the canopy past that. `up` at 1,000 balloons went from 15% overlaps to 2.9%; film's hash
// does not move (its canopy never moves that fast), Bullet's three do not either.
// Before (issue 17): all six re-pinned when added balloons began to appear where there is
// room (BalloonFactory::spawn): the scripts add 3 balloons in one step, which used to appear at
// one spot, inside each other (LayoutRoom.BalloonsAddedInOneStepDoNotAppearInsideEachOther); now
// the second and third go to the nearest free spot. Without adds nothing moved: `lahaut step`
// of seed, up, curtain (both backends) and film gives the same hashes before and after.
// Before: custom re-pinned when free balloons in the canopy got split substeps
// (CustomBackend::crossing_split) and released strings became inextensible hanging chains
// (StringSet::step_hanging): both act on the scripts' releases. Bullet as first pinned (issue 6).
constexpr Pinned kPinned[] = {
    {"custom", "seed", 300, 0x18f0e83966fbf00aull},
    {"custom", "up", 120, 0x5d0ee5dc02b9b40bull},
    {"custom", "curtain", 120, 0xedfdeef0c25bd7b5ull},
    {"bullet", "seed", 300, 0x177a3212e0752c1cull},
    {"bullet", "up", 120, 0x8172c0edf747b7dcull},
    {"bullet", "curtain", 120, 0xe7b0eeae1192a121ull},
};

SceneSpec scene(const std::string& name) {
  if (name == "up") return up_scene();
  return name == "curtain" ? curtain_scene() : seed_scene();
}

Controls script(int step, const SceneSpec& spec) {
  Controls c;
  c.thrust = {step < 60 ? 0.0 : spec.thrust.max, 0.0, step < 90 ? 0.0 : -0.5 * spec.thrust.max};
  if (step == 20) c.add_balloons = 3;
  if (step == 70) c.release_balloons = 2;
  return c;
}

uint64_t fly(const Pinned& p) {
  const SceneSpec spec = scene(p.scene);
  auto b = make_backend(p.backend);
  b->build(spec);
  for (int i = 0; i < p.steps; ++i) b->step(spec.dt, script(i, spec));
  EXPECT_FALSE(b->stats().diverged) << b->stats().divergence;
  return b->state_hash();
}

TEST(PinnedHashes, EachSceneOnEachBackendEndsInItsPinnedState) {
  for (const Pinned& p : kPinned) {
    const uint64_t actual = fly(p);
    EXPECT_EQ(actual, p.hash) << p.backend << " " << p.scene << ": actual 0x" << std::hex << actual
                              << "ull (see the top of this file before updating)";
  }
}

}  // namespace
}  // namespace lahaut
