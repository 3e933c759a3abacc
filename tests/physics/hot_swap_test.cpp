// The hot swap at the backend level (Backend::export_state / build_from), both directions, at
// three moments of `up` (on the ground, climbing, balloons freed and in flight): nothing moves by
// more than 1% of the smallest balloon radius at the switch (house, balloon centres and knots,
// string particles, curtain particles), the balloons keep their sizes, strings and colours,
// attached or free, and the flight goes on to the same equilibrium the original model gives.
// A Bullet world built from a state saves and restores bit for bit (its replay starts from that
// state), and a state whose arrays disagree is refused without touching the backend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "backend.hpp"
#include "forces.hpp"
#include "scenes/scenes.hpp"
#include "world_state.hpp"

namespace lahaut {
namespace {

// `up` at a test's size: 80 balloons under a house as much lighter (the tethers lift it), so it
// climbs to about the same altitude with its curtains and 7-particle strings.
SceneSpec scene() {
  SceneSpec s = up_scene();
  s.house.mass *= 80.0 / s.balloons.count;
  s.house.drag *= 80.0 / s.balloons.count;
  s.balloons.count = 80;
  return s;
}

constexpr int kReleased = 8;     // freed at t = 7 s, in the third moment
constexpr int kReleaseStep = 420;

void step_to(Backend& b, const SceneSpec& spec, long from, long to) {
  for (long i = from; i < to; ++i) {
    Controls c;
    if (i == kReleaseStep) c.release_balloons = kReleased;
    b.step(spec.dt, c);
  }
}

double smallest_radius(const WorldState& w) {
  double r = 1e9;
  for (const BalloonState& b : w.balloons) r = std::min(r, b.small_radius);
  return r;
}

struct Case {
  std::string from, to;
  long step;  // the moment of the switch
  const char* moment;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.from << "->" << c.to << " at " << c.moment; }

class HotSwap : public testing::TestWithParam<Case> {
 protected:
  // The case's `from` backend flown to its moment (a) and the `to` backend built from its state (b).
  void SetUp() override {
    const Case& c = GetParam();
    a = make_backend(c.from);
    a->build(spec);
    step_to(*a, spec, 0, c.step);
    before = a->export_state();
    b = make_backend(c.to);
    b->build_from(spec, before);
  }
  const SceneSpec spec = scene();
  std::unique_ptr<Backend> a, b;
  WorldState before;
};

TEST_P(HotSwap, NothingJumpsAndEverythingCarriesOver) {
  const Case& c = GetParam();
  ASSERT_FALSE(a->stats().diverged) << a->stats().divergence;
  const WorldState after = b->export_state();

  // The moment is what it says.
  const double height = before.house_position.y - spec.ground.height;
  if (std::string(c.moment) == "ground") {
    EXPECT_LT(height, 0.05);
  } else if (std::string(c.moment) == "climbing") {
    EXPECT_GT(before.house_velocity.y, 0.1) << "at y = " << height;
  }

  const double bound = 0.01 * smallest_radius(before);
  const StateJump j = state_jump(before, after);
  EXPECT_LE(j.house, bound);
  EXPECT_LE(j.balloons, bound);
  EXPECT_LE(j.knots, bound);
  EXPECT_LE(j.strings, bound);
  EXPECT_LE(j.curtains, bound);
  RecordProperty("max_jump_over_radius", std::to_string(j.max() / smallest_radius(before)));

  EXPECT_DOUBLE_EQ(b->time(), a->time());
  EXPECT_EQ(after.steps, before.steps);
  EXPECT_EQ(after.spawn_rng, before.spawn_rng);
  ASSERT_EQ(after.balloons.size(), before.balloons.size());
  int free = 0;
  for (size_t i = 0; i < before.balloons.size(); ++i) {
    const BalloonState &p = before.balloons[i], &q = after.balloons[i];
    EXPECT_EQ(q.attached, p.attached) << "balloon " << i;
    free += p.attached ? 0 : 1;
    EXPECT_NEAR(q.free_age, p.free_age, 1e-6) << "balloon " << i;
    EXPECT_NEAR(q.radius, p.radius, 1e-6 * p.radius);
    EXPECT_NEAR(q.string_length, p.string_length, 1e-6 * p.string_length);
    EXPECT_LE(glm::length(q.velocity - p.velocity), 1e-4 * (1.0 + glm::length(p.velocity)));
    EXPECT_LE(glm::length(q.anchor - p.anchor), 1e-6);
  }
  EXPECT_EQ(free, c.step > kReleaseStep ? kReleased : 0);
  EXPECT_LE(glm::length(after.house_velocity - before.house_velocity), 1e-5);

  // What readers see: the snapshot of the new world against the old one's.
  WorldSnapshot sa, sb;
  a->snapshot(sa);
  b->snapshot(sb);
  EXPECT_LE(glm::length(sa.house_position - sb.house_position), bound);
  ASSERT_EQ(sa.balloons.size(), sb.balloons.size());
  for (size_t i = 0; i < sa.balloons.size(); ++i)
    EXPECT_LE(glm::length(sa.balloons[i].position - sb.balloons[i].position), bound) << "balloon " << i;
  EXPECT_EQ(a->stats().balloons_attached, b->stats().balloons_attached);
  EXPECT_EQ(a->stats().balloons_free, b->stats().balloons_free);
}

// After the switch the house goes on climbing and comes to rest where the tethers model puts it
// (forces::tethers_equilibrium_altitude over the heights of the balloons still attached), as an
// uninterrupted run does.
TEST_P(HotSwap, TheFlightGoesOnToTheSameEquilibrium) {
  const Case& c = GetParam();
  const double y0 = b->export_state().house_position.y;
  const long end = std::lround(40.0 / spec.dt);
  double lowest = y0;
  for (long i = c.step; i < end; i += 30) {
    step_to(*b, spec, i, std::min(end, i + 30));
    const double y = b->export_state().house_position.y;
    lowest = std::min(lowest, y);
    ASSERT_FALSE(b->stats().diverged) << b->stats().divergence;
  }
  const int attached = b->stats().balloons_attached;
  EXPECT_EQ(attached, spec.balloons.count - kReleased);  // released before or after the switch
  WorldSnapshot snap;
  b->snapshot(snap);
  std::vector<double> heights;
  for (const BalloonView& v : snap.balloons)
    if (v.attached) heights.push_back(v.position.y - snap.house_position.y);
  const double expected = forces::tethers_equilibrium_altitude(spec, heights);
  const double y = b->export_state().house_position.y;
  EXPECT_NEAR(y, expected, 0.1 * expected) << "from y = " << y0 << " at the switch";
  EXPECT_GE(lowest, spec.ground.height - 0.01) << "below the ground after the switch";
  EXPECT_GT(y, y0) << "the house stopped climbing";
  RecordProperty("altitude_at_40s", std::to_string(y));
}

INSTANTIATE_TEST_SUITE_P(
    BothDirections, HotSwap,
    testing::Values(Case{"custom", "bullet", 6, "ground"}, Case{"custom", "bullet", 300, "climbing"},
                    Case{"custom", "bullet", 480, "freed"}, Case{"bullet", "custom", 6, "ground"},
                    Case{"bullet", "custom", 300, "climbing"}, Case{"bullet", "custom", 480, "freed"}),
    [](const testing::TestParamInfo<Case>& i) {
      return i.param.from + "_to_" + i.param.to + "_" + i.param.moment;
    });

// A Bullet world built from a state is saved as that state and the steps since: restoring it
// (into a fresh backend) gives the very same world, and it goes on bit for bit.
TEST(HotSwapState, ABulletWorldBuiltFromAStateRestoresExactly) {
  const SceneSpec spec = scene();
  auto custom = make_backend("custom");
  custom->build(spec);
  step_to(*custom, spec, 0, 150);
  auto bullet = make_backend("bullet");
  bullet->build_from(spec, custom->export_state());
  step_to(*bullet, spec, 150, 170);
  const std::vector<uint8_t> saved = bullet->save_state();
  const uint64_t at = bullet->state_hash();
  step_to(*bullet, spec, 170, 200);
  const uint64_t later = bullet->state_hash();

  auto fresh = make_backend("bullet");
  fresh->restore_state(saved);
  EXPECT_EQ(fresh->state_hash(), at);
  step_to(*fresh, spec, 170, 200);
  EXPECT_EQ(fresh->state_hash(), later);
}

// Both backends take their own export back: a round trip custom -> bullet -> custom carries the
// world within the bound too (the string particles of a sleeping custom string come back awake).
TEST(HotSwapState, ARoundTripStaysWithinTheBound) {
  const SceneSpec spec = scene();
  auto custom = make_backend("custom");
  custom->build(spec);
  step_to(*custom, spec, 0, 200);
  const WorldState start = custom->export_state();
  auto bullet = make_backend("bullet");
  bullet->build_from(spec, start);
  auto back = make_backend("custom");
  back->build_from(spec, bullet->export_state());
  const StateJump j = state_jump(start, back->export_state());
  EXPECT_LE(j.max(), 0.01 * smallest_radius(start));
}

// Bullet states saved before a replay could start from a world state (version 1: no mark for
// it after the scene) still restore, to the same world.
TEST(HotSwapState, AVersionOneBulletStateStillRestores) {
  const SceneSpec spec = scene();
  auto b = make_backend("bullet");
  b->build(spec);
  step_to(*b, spec, 0, 20);
  std::vector<uint8_t> v1 = b->save_state();
  auto u64 = [&](size_t at) {
    uint64_t n;
    std::memcpy(&n, v1.data() + at, sizeof n);
    return static_cast<size_t>(n);
  };
  // "LHBT", version, name (length + chars), "RLOG", scene TOML (length + chars), then the mark.
  size_t at = 8;
  at += 8 + u64(at);
  at += 4;
  at += 8 + u64(at);
  ASSERT_LT(at, v1.size());
  ASSERT_EQ(v1[at], 0) << "a world built from a scene has no world state in its log";
  v1.erase(v1.begin() + static_cast<ptrdiff_t>(at));
  const uint32_t one = 1;
  std::memcpy(v1.data() + 4, &one, sizeof one);
  auto restored = make_backend("bullet");
  restored->restore_state(v1);
  EXPECT_EQ(restored->state_hash(), b->state_hash());
}

TEST(HotSwapState, AStateWhoseArraysDisagreeIsRefusedAndChangesNothing) {
  const SceneSpec spec = scene();
  for (const std::string& name : backend_names()) {
    auto b = make_backend(name);
    b->build(spec);
    step_to(*b, spec, 0, 10);
    const uint64_t before = b->state_hash();
    WorldState bad = b->export_state();
    bad.string_x.pop_back();
    EXPECT_THROW(b->build_from(spec, bad), StateError) << name;
    EXPECT_EQ(b->state_hash(), before) << name;
  }
}

TEST(HotSwapState, TheBytesOfAWorldStateReadBackTheSame) {
  const SceneSpec spec = scene();
  auto b = make_backend("custom");
  b->build(spec);
  step_to(*b, spec, 0, 150);
  const WorldState w = b->export_state();
  StateWriter out;
  put_world_state(out, w);
  StateReader in(out.bytes());
  const WorldState r = get_world_state(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(state_jump(w, r).max(), 0.0);
  EXPECT_EQ(r.string_v, w.string_v);
  EXPECT_EQ(r.curtain_v, w.curtain_v);
  EXPECT_EQ(r.spawn_rng, w.spawn_rng);
  std::vector<uint8_t> truncated(out.bytes().begin(), out.bytes().begin() + out.bytes().size() / 2);
  StateReader half(truncated);
  EXPECT_THROW(get_world_state(half), StateError);
}

}  // namespace
}  // namespace lahaut
