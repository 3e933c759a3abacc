// The custom solver on the film-scale scenes, at reduced length (the full 600-step runs are
// `lahaut bench --scene film`'s): a second of `film` and of `liftoff` (both in the built-in cloud
// canopy) within the accuracy bounds (strings stretched under 2%, overlaps under 5% of a radius,
// no divergence), the flying house holding its height, the lift-off lifting off, and the same
// hash from the same scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "custom/custom_backend.hpp"
#include "scenes/scenes.hpp"

// Every allocation of this test program is counted, to check that stepping allocates nothing.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): left to the sanitizer's own, it would allocate
// memory that the free() above then releases (AddressSanitizer: alloc-dealloc-mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace lahaut {
namespace {

struct RunFigures {
  double stretch = 0.0, penetration = 0.0;
  bool diverged = false;
  double house_y = 0.0;
  uint64_t hash = 0;
  int contacts = 0;
};

RunFigures run(const SceneSpec& s, int steps) {
  CustomBackend b;
  b.build(s);
  RunFigures r;
  for (int i = 0; i < steps; ++i) {
    b.step(s.dt, {});
    const StepStats st = b.stats();
    r.stretch = std::max(r.stretch, st.max_string_stretch);
    r.penetration = std::max(r.penetration, st.max_penetration_ratio);
    r.diverged = r.diverged || st.diverged;
    r.contacts = st.contacts;
  }
  r.house_y = b.house().p.y;
  r.hash = b.state_hash();
  return r;
}

TEST(CustomFilm, ASecondOfTheFilmStaysWithinTheAccuracyBounds) {
  const SceneSpec s = film_scene();
  const RunFigures r = run(s, 60);
  std::printf("film, 60 steps: max stretch %.2e, max penetration %.4f of a radius, %d contacts\n",
              r.stretch, r.penetration, r.contacts);
  EXPECT_FALSE(r.diverged);
  EXPECT_LT(r.stretch, 0.02);
  EXPECT_LT(r.penetration, 0.05);
  // The balloons press on each other. Laid out in the cloud on a lattice, top down, fewer touch
  // than in the strings' ball did (6,634 contacts after a second, against more than one a
  // balloon there), but well over half a contact a balloon.
  EXPECT_GT(r.contacts, s.balloons.count / 2) << "the balloons press on each other";
  // A stable height: the canopy's pull holds the house where it starts. (Laid out at rest, the
  // canopy settles: in the first second the house sinks by a few hundredths, 0.3% of its
  // height, and keeps between 9.87 and 9.97 over 20 s; docs/canopy.md.)
  EXPECT_NEAR(r.house_y, s.house.position.y, 0.01 * s.house.position.y) << "a stable height";
}

TEST(CustomFilm, TheLiftOffLiftsOffWithinTheAccuracyBounds) {
  const SceneSpec s = liftoff_scene();
  const RunFigures r = run(s, 60);
  std::printf("liftoff, 60 steps: max stretch %.2e, max penetration %.4f, house at y = %.2f\n",
              r.stretch, r.penetration, r.house_y);
  EXPECT_FALSE(r.diverged);
  EXPECT_LT(r.stretch, 0.02);
  EXPECT_LT(r.penetration, 0.05);
  // Off the lawn within a second (the canopy's own drag, 20,622 x 0.9, slows the climb: 0.18).
  EXPECT_GT(r.house_y, s.ground.height + 0.1) << "off the lawn within a second";
}

TEST(CustomFilm, TheStepLoopAllocatesNothingOnceTheCanopyHasSettled) {
  SceneSpec s = film_scene();
  s.balloons.count = 2000;
  CustomBackend b;
  b.build(s);
  for (int i = 0; i < 180; ++i) b.step(s.dt, {});  // buffers reach their working sizes
  const long before = g_allocations.load();
  for (int i = 0; i < 120; ++i) b.step(s.dt, {});
  const long during = g_allocations.load() - before;
  EXPECT_EQ(during, 0) << "allocations in 120 steps";
  EXPECT_GT(b.solver().rebuilds(), 1) << "the contact list was rebuilt on the way";
}

TEST(CustomFilm, OneThreadOrTwoGiveTheSameState) {
  SceneSpec s = film_scene();
  s.balloons.count = CustomBackend::kParallelFromBalloons;
  CustomBackend one, two;
  two.set_threads(2);
  one.build(s);
  two.build(s);
  ASSERT_EQ(two.threads(), 2);
  for (int i = 0; i < 40; ++i) {
    one.step(s.dt, {});
    two.step(s.dt, {});
  }
  EXPECT_EQ(one.state_hash(), two.state_hash());
  EXPECT_EQ(one.stats().max_penetration_ratio, two.stats().max_penetration_ratio);
}

// A scene too small to share its step keeps to one thread by itself, with two allowed, and takes
// the second once balloons added in flight bring it to kParallelFromBalloons; the state is the
// one-thread run's throughout.
TEST(CustomFilm, ASmallSceneKeepsToOneThreadUntilItGrows) {
  SceneSpec s = film_scene();
  s.balloons.count = CustomBackend::kParallelFromBalloons - 2;
  CustomBackend one, two;
  two.set_threads(2);
  one.build(s);
  two.build(s);
  EXPECT_EQ(two.threads(), 1);
  Controls add;
  add.add_balloons = 1;
  for (int i = 0; i < 4; ++i) {
    one.step(s.dt, add);
    two.step(s.dt, add);
    EXPECT_EQ(two.threads(), i == 0 ? 1 : 2) << "step " << i;
  }
  for (int i = 0; i < 20; ++i) {
    one.step(s.dt, {});
    two.step(s.dt, {});
  }
  EXPECT_EQ(one.state_hash(), two.state_hash());
  two.set_threads(1);
  EXPECT_EQ(two.threads(), 1);
}

TEST(CustomFilm, SameSceneSameHash) {
  SceneSpec s = film_scene();
  s.balloons.count = 1500;
  EXPECT_EQ(run(s, 30).hash, run(s, 30).hash);
}

}  // namespace
}  // namespace lahaut
