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

// Last updated: custom re-pinned when free balloons in the canopy got split substeps
// (CustomBackend::crossing_split) and released strings became inextensible hanging chains
// (StringSet::step_hanging): both act on the scripts' releases. Bullet as first pinned (issue 6).
constexpr Pinned kPinned[] = {
    {"custom", "seed", 300, 0xfac14be7bbea8c86ull},
    {"custom", "up", 120, 0x7dbd749d42d64e8ull},
    {"custom", "curtain", 120, 0x3ff4558edfdf5b1ull},
    {"bullet", "seed", 300, 0x2002b6561b076e07ull},
    {"bullet", "up", 120, 0x41477eb9776e9cdaull},
    {"bullet", "curtain", 120, 0x71220845327870c4ull},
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
