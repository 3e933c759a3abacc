// The custom solver on the film-scale scenes, at reduced length (the full 600-step runs are
// `lahaut bench --scene film`'s): a second of `film` and of `liftoff` within the accuracy bounds
// (strings stretched under 2%, overlaps under 5% of a radius, no divergence), the flying house
// holding its height, the lift-off lifting off, and the same hash from the same scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "custom/custom_backend.hpp"
#include "scenes/scenes.hpp"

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
  EXPECT_GT(r.contacts, s.balloons.count) << "the balloons press on each other";
  EXPECT_NEAR(r.house_y, s.house.position.y, 1e-6) << "a stable height";
}

TEST(CustomFilm, TheLiftOffLiftsOffWithinTheAccuracyBounds) {
  const SceneSpec s = liftoff_scene();
  const RunFigures r = run(s, 60);
  std::printf("liftoff, 60 steps: max stretch %.2e, max penetration %.4f, house at y = %.2f\n",
              r.stretch, r.penetration, r.house_y);
  EXPECT_FALSE(r.diverged);
  EXPECT_LT(r.stretch, 0.02);
  EXPECT_LT(r.penetration, 0.05);
  EXPECT_GT(r.house_y, s.ground.height + 0.2) << "off the lawn within a second";
}

TEST(CustomFilm, SameSceneSameHash) {
  SceneSpec s = film_scene();
  s.balloons.count = 1500;
  EXPECT_EQ(run(s, 30).hash, run(s, 30).hash);
}

}  // namespace
}  // namespace lahaut
