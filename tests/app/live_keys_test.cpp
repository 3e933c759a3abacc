// Every live key of the scene key table (Key::live) on both backends: a value changed while the
// scene runs (Backend::update_params, Simulation::apply_live_params) must change what the key is
// for, without a rebuild. Each key is flown twice through the same script, once unchanged and
// once with the key changed after a few steps, and the two runs must part: the state hash after
// the run differs (the default check), or a specific observable moves (the colour of balloons
// added after the change, the thrust a key press gives); for the flock's and the exhaust's keys,
// what the renderer draws of them (birds, pipes, billboards) after the run. A key a backend
// does not use at all (the custom solver's string sleep on Bullet) must then leave that
// backend's run exactly as it was, so "live" never claims more than a backend does. (That
// every key is in a sandbox panel or documented as file only: scene_docs_test.)
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "app/sandbox/param_table.hpp"
#include "app/sandbox/thrust_control.hpp"
#include "physics/backend.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"
#include "physics/scenes/scenes.hpp"
#include "physics/state_hash.hpp"
#include "sim/simulation.hpp"

namespace lahaut {
namespace {

using scene_keys::Key;

constexpr int kChangeAt = 10;  // steps flown before the key changes
constexpr int kSteps = 150;

// The seed scene made to exercise every live key within 2.5 s: the house on the ground (lift
// below its weight) so that the motor drags it across the lawn against ground friction,
// curtains in a wind, balloons added after the change (spawn keys, palette) and released
// (free lifetime).
SceneSpec test_scene() {
  SceneSpec s = seed_scene();
  s.balloons.lift = 0.5;  // 5 * 0.5 = 2.5 < the house's weight of 4: it stays on the lawn
  s.air.wind = {0.3, 0.0, 0.2};
  return s;
}

Controls script(int step, const SceneSpec& spec) {
  Controls c;
  c.thrust = {spec.thrust.max, 0.0, 0.0};  // the backends take it capped (Simulation caps it)
  if (step == 30) c.add_balloons = 3;
  if (step == 40) c.release_balloons = 2;
  return c;
}

// The changed value of a key: one that must show within the run, and passes validation.
void perturb(const Key& k, SceneSpec& s) {
  const std::string name = k.full_name();
  if (name == "ground.friction") return void(s.ground.friction = 0.05);
  if (name == "strings.sleep_speed") return void(s.strings.sleep_speed = 1.0);
  if (name == "strings.sleep_age") return void(s.strings.sleep_age = 0.0);
  if (name == "balloons.free_lifetime") return void(s.balloons.free_lifetime = 0.3);
  if (name == "balloons.palette") return void(s.balloons.palette = {{0.1, 0.9, 0.1}});
  k.visit(s, [](auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, double>) v = 1.5 * v + 0.1;
    else if constexpr (std::is_same_v<T, int>) v = v + 1;
    else if constexpr (std::is_same_v<T, bool>) v = !v;
    else if constexpr (std::is_same_v<T, uint64_t>) v = v + 1;
    else if constexpr (std::is_same_v<T, std::string>) v += "x";
    else if constexpr (std::is_same_v<T, Vec3>) v = 1.5 * v + Vec3{0.3, 0.2, 0.1};
    else if constexpr (std::is_same_v<T, float>) v = 1.5f * v + 0.1f;
    else if constexpr (std::is_same_v<T, glm::vec3>) v = 0.5f * v + glm::vec3(0.1f);
    else if constexpr (std::is_same_v<T, std::vector<Vec2>>) v.push_back(Vec2{0.5});
    else v.push_back(Vec3{0.5});
  });
}

// sleep_age only acts with a sleep speed at which strings can sleep: the base run of that key
// has a high sleep speed and an age no run reaches, so that the change is the age alone.
SceneSpec base_for(const Key& k) {
  SceneSpec s = test_scene();
  if (k.full_name() == "strings.sleep_age") {
    s.strings.sleep_speed = 1.0;
    s.strings.sleep_age = 100.0;
  }
  // A string's drag acts on its balloon under the tethers model only (under the seed's the
  // balloons' forces never reach the house, and the string's drag is not one of them).
  if (k.full_name() == "strings.drag") s.house.lift_model = "tethers";
  return s;
}

struct Flight {
  uint64_t hash = 0;
  std::vector<glm::vec3> added_colours;  // of the balloons added after the change
  bool diverged = false;
};

Flight fly(const std::string& backend, const SceneSpec& base, const SceneSpec* changed) {
  auto b = make_backend(backend);
  b->build(base);
  SceneSpec now = base;
  for (int i = 0; i < kSteps; ++i) {
    if (i == kChangeAt && changed) {
      now = *changed;
      b->update_params(now);
    }
    b->step(now.dt, script(i, now));
  }
  Flight r;
  r.hash = b->state_hash();
  r.diverged = b->stats().diverged;
  WorldSnapshot snap;
  b->snapshot(snap);
  for (const BalloonView& v : snap.balloons)
    if (v.attached) r.added_colours.push_back(v.color);
  // The last three attached were added at step 30 (the releases take the most recent first,
  // and release 2 of the 3): keep the colours of all attached; the check compares sets.
  return r;
}

bool is_caller_key(const Key& k) { return k.table == "thrust"; }  // read by the caller, not the step

// Keys a backend does not use at all: a change, live or built, leaves its run as it was.
bool unused_by(const std::string& backend, const Key& k) {
  return backend == "bullet" && (k.full_name() == "strings.sleep_speed" || k.full_name() == "strings.sleep_age");
}

TEST(LiveKeys, EveryLivePhysicsKeyChangesTheRunOnEveryBackendThatUsesIt) {
  int checked = 0;
  for (const std::string& backend : backend_names()) {
    for (const Key& k : scene_keys::table()) {
      if (!k.live || is_anim_key(k) || is_caller_key(k)) continue;
      SCOPED_TRACE(backend + " " + k.full_name());
      const SceneSpec base = base_for(k);
      SceneSpec changed = base;
      perturb(k, changed);
      ASSERT_NO_THROW(validate_scene(changed, "test"));
      ASSERT_FALSE(scene_equal(base, changed));
      const Flight a = fly(backend, base, nullptr);
      const Flight b = fly(backend, base, &changed);
      EXPECT_FALSE(a.diverged || b.diverged);
      if (unused_by(backend, k)) {
        EXPECT_EQ(a.hash, b.hash) << "the backend should not use this key";
        auto built = make_backend(backend);
        built->build(changed);
        auto plain = make_backend(backend);
        plain->build(base);
        for (int i = 0; i < kSteps; ++i) built->step(base.dt, script(i, base)), plain->step(base.dt, script(i, base));
        EXPECT_EQ(built->state_hash(), plain->state_hash()) << "not live, yet used at build";
        continue;
      }
      if (k.full_name() == "balloons.palette") {
        // Colours are not state: the balloons added after the change take the new palette.
        int green = 0;
        for (const glm::vec3& c : b.added_colours) green += c == glm::vec3(0.1f, 0.9f, 0.1f);
        EXPECT_EQ(green, 1) << "the one balloon added at step 30 and still attached";
        for (const glm::vec3& c : a.added_colours) EXPECT_NE(c, glm::vec3(0.1f, 0.9f, 0.1f));
      } else {
        EXPECT_NE(a.hash, b.hash) << "changing it live changed nothing";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

// What the renderer draws of the animation layer, hashed: birds (position, orientation, wing
// beat, size), pipes (their radius profile) and billboards (position, size, colour).
uint64_t anim_hash(const AnimSnapshot& a) {
  StateHasher h;
  for (const AnimBird& b : a.birds) h.add(b.position), h.add(b.orientation), h.add(b.flap), h.add(b.scale);
  for (const AnimPipe& p : a.pipes) h.add(p.base), h.add(p.radius), h.add(p.length), h.add(p.profile);
  for (const AnimBillboard& b : a.billboards) h.add(b.position), h.add(b.size), h.add(b.color), h.add(b.glow);
  h.add(a.bell);
  return h.value();
}

void perturb_anim(const Key& k, SceneSpec& s) {
  const std::string name = k.full_name();
  if (name == "birds.count") return void(s.birds.count = 7);
  if (name == "flock.max_neighbours") return void(s.flock.max_neighbours = 2.0f);
  // Clamps and bounds that the seed's flock meets only when they are made large (or small).
  if (name == "flock.house_min_distance") return void(s.flock.house_min_distance = 5.0f);
  if (name == "flock.ground_min_height") return void(s.flock.ground_min_height = 20.0f);
  if (name == "flock.ground_clearance") return void(s.flock.ground_clearance = 8.0f);
  if (name == "flock.canopy_cell") return void(s.flock.canopy_cell = 0.4f);
  if (name == "flock.max_bank") return void(s.flock.max_bank = 0.05f);
  if (name == "exhaust.max_particles") return void(s.exhaust.max_particles = 5);
  if (name == "exhaust.bell_start") return void(s.exhaust.bell_start = 0.8f);
  k.visit(s, [&](auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, float>) v = k.range.contains(1.5f * v + 0.1f) ? 1.5f * v + 0.1f : 0.5f * v;
    else if constexpr (std::is_same_v<T, int>) v = v + 3;
    else if constexpr (std::is_same_v<T, bool>) v = !v;
    else if constexpr (std::is_same_v<T, glm::vec3>) v = glm::vec3(0.2f, 0.7f, 0.3f);
  });
}

// The flock and the exhaust: 20 birds around the seed house, the motor idle for 1.5 s (smoke
// puffs) and then on (bell, flames); the key changes at step 10 through apply_live_params.
uint64_t fly_anim(const SceneSpec& base, const SceneSpec* changed) {
  Simulation sim(base, "custom");
  for (int i = 0; i < kSteps; ++i) {
    if (i == kChangeAt && changed) sim.apply_live_params(*changed);
    sim.set_thrust(i < 90 ? Vec3{0.0} : Vec3{sim.spec().thrust.max, 0.0, 0.0});
    sim.step();
  }
  return anim_hash(sim.anim_snapshot());
}

// A row the sandbox greys out as inert (sandbox::inert_reason) truly moves nothing: under the
// tethers model, changing it live leaves both backends' runs exactly as they were; and the same
// key acts under the seed model (the test above), so the grey is the scene's, not the key's.
TEST(LiveKeys, ARowThePanelGreysOutAsInertMovesNothing) {
  SceneSpec base = test_scene();
  base.house.lift_model = "tethers";
  int inert = 0;
  for (const sandbox::ParamRow& r : sandbox::param_rows()) {
    if (!r.key || !sandbox::inert_reason(r, base)) continue;
    ++inert;
    EXPECT_EQ(sandbox::inert_reason(r, test_scene()), nullptr) << r.key_name() << " under the seed model";
    SceneSpec changed = base;
    perturb(*r.key, changed);
    for (const std::string& backend : backend_names())
      EXPECT_EQ(fly(backend, base, &changed).hash, fly(backend, base, nullptr).hash)
          << r.key_name() << " on " << backend;
  }
  EXPECT_GE(inert, 1);  // balloons.lift
}

TEST(LiveKeys, EveryLiveFlockAndExhaustKeyChangesWhatIsDrawn) {
  const SceneSpec seed = seed_scene(), up = up_scene();
  ASSERT_EQ(seed.birds.count, 20);
  const uint64_t plain_seed = fly_anim(seed, nullptr);
  EXPECT_EQ(fly_anim(seed, nullptr), plain_seed);  // deterministic, so a difference is the key's
  const uint64_t plain_up = fly_anim(up, nullptr);
  int checked = 0;
  for (const Key& k : scene_keys::table()) {
    if (!k.live || !is_anim_key(k)) continue;
    SCOPED_TRACE(k.full_name());
    // The balloon canopy's cells matter only where there is a canopy: `up`'s 400 balloons.
    const bool canopy = k.full_name() == "flock.canopy_cell";
    const SceneSpec& base = canopy ? up : seed;
    const uint64_t plain = canopy ? plain_up : plain_seed;
    SceneSpec changed = base;
    perturb_anim(k, changed);
    ASSERT_NO_THROW(validate_scene(changed, "test"));
    ASSERT_FALSE(scene_equal(base, changed));
    EXPECT_NE(fly_anim(base, &changed), plain) << "changing it live changed nothing drawn";
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

// Steer-to-avoid off from a scene file reaches the flock: the same file in any command (they
// all build the Simulation from the scene) gives the flock without it, and another flight.
TEST(LiveKeys, SteerToAvoidTurnsOffFromASceneFile) {
  const SceneSpec off = load_scene_string("extends = \"seed\"\n[flock]\nsteer_to_avoid = false\n", "t.toml", {});
  EXPECT_FALSE(off.flock.steer_to_avoid);
  Simulation a(seed_scene(), "custom"), b(off, "custom");
  EXPECT_TRUE(a.anim().flock().spec().steer_to_avoid);
  EXPECT_FALSE(b.anim().flock().spec().steer_to_avoid);
  for (int i = 0; i < 120; ++i) a.step(), b.step();
  EXPECT_NE(anim_hash(a.anim_snapshot()), anim_hash(b.anim_snapshot()));
  EXPECT_EQ(a.backend().state_hash(), b.backend().state_hash());  // the physics is the same
  EXPECT_NE(a.state_hash(), b.state_hash());                      // the state hash is not
}

// thrust.max caps the motor where the simulation hands it to the backend; thrust.per_event is
// what one arrow key press adds (the sandbox's ThrustControl reads the running scene's).
TEST(LiveKeys, ThrustKeysActOnTheNextControl) {
  for (const std::string& backend : backend_names()) {
    SCOPED_TRACE(backend);
    Simulation sim(test_scene(), backend);
    sim.set_thrust({10.0, 0.0, 0.0});
    EXPECT_DOUBLE_EQ(sim.controls().thrust.x, test_scene().thrust.max);
    SceneSpec live = sim.spec();
    live.thrust.max = 2.5;
    live.thrust.per_event = 0.7;
    sim.apply_live_params(live);
    sim.set_thrust({10.0, 0.0, 0.0});
    EXPECT_DOUBLE_EQ(sim.controls().thrust.x, 2.5);
    sandbox::ThrustControl control;
    control.press(sandbox::Arrow::kRight, sim.spec().thrust);
    EXPECT_DOUBLE_EQ(std::abs(control.thrust().x), 0.7);
  }
}

// A key that is not live is not taken by apply_live_params: the running scene keeps its value
// until a rebuild (the sandbox never sends one, the table says so).
TEST(LiveKeys, KeysThatAreNotLiveAreNotTakenLive) {
  Simulation sim(test_scene(), "custom");
  for (const Key& k : scene_keys::table()) {
    if (k.live) continue;
    SCOPED_TRACE(k.full_name());
    SceneSpec changed = sim.spec();
    perturb(k, changed);
    sim.apply_live_params(changed);
    const bool same = k.visit_pair(sim.spec(), test_scene(), [](const auto& a, const auto& b) { return a == b; });
    EXPECT_TRUE(same);
  }
}

}  // namespace
}  // namespace lahaut
