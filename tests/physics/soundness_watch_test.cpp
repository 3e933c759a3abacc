// Soundness is checked, not assumed (issue 17): SoundnessWatch (physics/divergence.*) reports a
// finite run as diverged once its overlaps, string stretch or kinetic energy stay past their
// bounds for more than kGarbageSteps steps; the bounds never fire on a registered scene at its
// own count on either backend; and a garbage run is reported with its part and parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "backend.hpp"
#include "custom/custom_backend.hpp"
#include "divergence.hpp"
#include "scenes/scene_registry.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

StepStats sound_stats() {
  StepStats st;
  st.max_penetration_ratio = 0.03;
  st.max_string_stretch = 0.01;
  st.kinetic_energy = 1.0;
  return st;
}

TEST(SoundnessWatch, APersistentOverlapPastTheBoundFiresAfterKGarbageSteps) {
  const SceneSpec s = up_scene();
  SoundnessWatch w;
  StepStats st = sound_stats();
  st.max_penetration_ratio = 2.3;
  for (int i = 0; i < kGarbageSteps; ++i) EXPECT_TRUE(w.check(s, st, 400, Vec3{0.0}, Vec3{0.0}, 7.0).part.empty()) << i;
  const SoundnessWatch::Finding f = w.check(s, st, 400, Vec3{0.0}, Vec3{0.0}, 7.0);
  EXPECT_EQ(f.part, "balloons");
  EXPECT_NE(f.why.find("overlap 230% of a radius"), std::string::npos) << f.why;
}

TEST(SoundnessWatch, ABriefExcursionDoesNotFire) {
  const SceneSpec s = up_scene();
  SoundnessWatch w;
  StepStats bad = sound_stats();
  bad.max_penetration_ratio = 0.9;
  bad.max_string_stretch = 0.9;
  bad.kinetic_energy = 1e12;
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i < kGarbageSteps; ++i) EXPECT_TRUE(w.check(s, bad, 400, Vec3{0.0}, Vec3{0.0}, 7.0).part.empty());
    EXPECT_TRUE(w.check(s, sound_stats(), 400, Vec3{0.0}, Vec3{0.0}, 7.0).part.empty());  // a sound step resets
  }
}

TEST(SoundnessWatch, StretchAndEnergyPastTheirBoundsFire) {
  const SceneSpec s = up_scene();
  {
    SoundnessWatch w;
    StepStats st = sound_stats();
    st.max_string_stretch = 1.0;
    SoundnessWatch::Finding f;
    for (int i = 0; i <= kGarbageSteps; ++i) f = w.check(s, st, 400, Vec3{0.0}, Vec3{0.0}, 7.0);
    EXPECT_EQ(f.part, "strings");
  }
  {
    SoundnessWatch w;
    StepStats st = sound_stats();
    st.kinetic_energy = 2.0 * kinetic_energy_bound(s, 400, 3.0, 7.0);
    SoundnessWatch::Finding f;
    for (int i = 0; i <= kGarbageSteps; ++i) f = w.check(s, st, 400, Vec3{0.0}, Vec3{3.0, 0.0, 0.0}, 7.0);
    EXPECT_EQ(f.part, "world");
    EXPECT_NE(f.why.find("kinetic energy"), std::string::npos);
  }
}

// The seed's lift model holds while the balloons can keep up with the house: a house rising faster
// than their terminal rise speed ((buoyancy - weight) / drag at its altitude) leaves them behind by
// the difference, and once that is kOutrunLag of the reach the run is reported. A house rising just
// under it (or as fast sideways, where the tethers stay taut) is never reported.
TEST(SoundnessWatch, AHouseThatOutrunsItsBalloonsIsReported) {
  SceneSpec s = seed_scene();
  s.house.fixed = false;
  // At the ground, and at one scale height up, where the buoyancy is 1/e of it.
  const double rise = (s.balloons.buoyancy + s.balloons.mass * s.gravity.y) / s.balloons.drag;
  ASSERT_GT(rise, 0.0);
  EXPECT_DOUBLE_EQ(balloon_rise_speed(s, s.ground.height), rise);
  const double high = s.ground.height + s.air.scale_height;
  EXPECT_NEAR(balloon_rise_speed(s, high),
              (s.balloons.buoyancy / std::exp(1.0) + s.balloons.mass * s.gravity.y) / s.balloons.drag, 1e-12);

  const Vec3 at{0.0, s.ground.height, 0.0};
  const double reach = 4.5;
  StepStats st = sound_stats();
  st.balloons_attached = 100;
  SoundnessWatch under, sideways, over;
  for (int i = 0; i < 1000; ++i) {
    EXPECT_TRUE(under.check(s, st, 100, at, Vec3{0.0, 0.99 * rise, 0.0}, reach).part.empty());
    EXPECT_TRUE(sideways.check(s, st, 100, at, Vec3{2.0 * rise, 0.0, 0.0}, reach).part.empty());
  }
  // 1 unit/s faster than the balloons: the lag passes a quarter of the reach after reach / 4 / dt
  // steps, not before.
  const int steps = static_cast<int>(std::ceil(kOutrunLag * reach / s.dt));
  SoundnessWatch::Finding f;
  int fired = -1;
  for (int i = 1; i <= steps + 2 && fired < 0; ++i) {
    f = over.check(s, st, 100, at, Vec3{0.0, rise + 1.0, 0.0}, reach);
    if (!f.part.empty()) fired = i;
  }
  EXPECT_NEAR(fired, steps, 1);
  EXPECT_EQ(f.part, "house");
  EXPECT_NE(f.why.find("outruns"), std::string::npos) << f.why;
  // A fixed house, or one with no balloon on it, rises by other means.
  s.house.fixed = true;
  SoundnessWatch fixed;
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(fixed.check(s, st, 100, at, Vec3{0.0, 2.0 * rise, 0.0}, reach).part.empty());
}


TEST(SoundnessWatch, TheEnergyBoundIsTheMovingMassAtTerminalSpeedAndTheSwingsWork) {
  SceneSpec s = seed_scene();
  s.curtains.count = 0;
  s.house.fixed = false;
  const double g = std::abs(s.gravity.y);
  const double v_rel = (s.balloons.buoyancy + s.balloons.mass * g) / s.balloons.drag +
                       std::sqrt(2.0) * s.balloons.spawn_speed;  // no wind in the seed scene
  const double per_string = s.strings.particles * s.strings.particle_mass;
  const double mass = s.house.mass + 5 * (s.balloons.mass + per_string);
  const double v = 2.0 + v_rel;
  // Five balloons reaching 4.5: a swing of 9 against buoyancy and weight.
  const double work = 5 * (s.balloons.buoyancy + (s.balloons.mass + per_string) * g) * 9.0;
  EXPECT_NEAR(kinetic_energy_bound(s, 5, 2.0, 4.5), kEnergyMargin * (0.5 * mass * v * v + work), 1e-9);
  s.balloons.drag = 0.0;  // no terminal speed: no bound
  EXPECT_TRUE(std::isinf(kinetic_energy_bound(s, 5, 2.0, 4.5)));
}

// Two seconds of every registered scene at its own count: none is called garbage. The film-sized
// scenes (film, liftoff, film_flight, stress: 10,000 balloons and more) on the custom backend
// only, for one second (CI time: Bullet takes a tenth of a second a step there, and seconds at
// stress's 125,000); stress not under AddressSanitizer (minutes there).
TEST(SoundnessWatch, NoRegisteredSceneAtItsOwnCountFires) {
  for (const SceneEntry& e : scene_registry()) {
    const SceneSpec s = e.build();
    const bool film = s.balloons.count >= 10000;
#if defined(__SANITIZE_ADDRESS__)
    if (s.balloons.count > 100000) continue;
#endif
    for (const char* backend : {"custom", "bullet"}) {
      if (film && std::string(backend) == "bullet") continue;
      SCOPED_TRACE(e.name + " on " + backend);
      auto b = make_backend(backend);
      b->build(s);
      const int steps = static_cast<int>((film ? 1.0 : 2.0) / s.dt);
      for (int i = 0; i < steps; ++i) {
        b->step(s.dt, Controls{});
        ASSERT_FALSE(b->stats().diverged) << "step " << i << ": " << b->stats().divergence;
      }
    }
  }
}

TEST(SoundnessWatch, AFiniteGarbageRunIsReportedDivergedAndStops) {
  // Every balloon of up thrown at 1000 units/s, step after step (finite, under the speed bound of
  // 10^4): far more energy than the scene's forces could give, and the tethers pull them into
  // each other. Reported with its part and parameters.
  CustomBackend b;
  const SceneSpec s = up_scene();
  b.build(s);
  for (int i = 0; i < b.balloons().size(); ++i) b.balloons().v[i] = Vec3{0.0, 1000.0, 0.0};
  b.step(s.dt, Controls{});  // the solver takes its state from the balloons at the next step
  int steps = 1;
  while (!b.stats().diverged && steps < 5 * kGarbageSteps) {
    for (int i = 0; i < b.balloons().size(); ++i) b.balloons().v[i] = Vec3{0.0, 1000.0, 0.0};
    b.step(s.dt, Controls{});
    ++steps;
  }
  ASSERT_TRUE(b.stats().diverged);
  // Thrown into each other along their strings, they report the overlap or the energy first; or,
  // as their tethers pull the house (house.lift_model "tethers"), the house yanked up faster than
  // any balloon can rise.
  const std::string& why = b.stats().divergence;
  EXPECT_TRUE(why.rfind("world: kinetic energy", 0) == 0 || why.rfind("balloons: overlap", 0) == 0 ||
              why.rfind("house: rises", 0) == 0)
      << why;
  EXPECT_NE(why.find("past "), std::string::npos) << why;
  EXPECT_NE(b.stats().divergence.find("strings.stiffness = "), std::string::npos) << b.stats().divergence;
  const uint64_t h = b.state_hash();
  b.step(s.dt, Controls{});
  EXPECT_EQ(b.state_hash(), h) << "a diverged backend stops";
  // Saved and restored, it is still diverged with the same report.
  CustomBackend c;
  c.restore_state(b.save_state());
  EXPECT_TRUE(c.stats().diverged);
  EXPECT_EQ(c.stats().divergence, b.stats().divergence);
}

}  // namespace
}  // namespace lahaut
