// Backend::save_state / restore_state on both backends: a state saved at step k and restored
// (into a fresh backend, or into the same one after it went on) continues bit for bit as the
// uninterrupted run does, through adds, releases, the motor and a live parameter change; bytes
// that are not a state are refused with StateError and change nothing.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "backend.hpp"
#include "scenes/scenes.hpp"
#include "state_io.hpp"

namespace lahaut {
namespace {

// A flight that adds, releases, fires the motor and changes a live parameter on the way.
Controls script(int step, const SceneSpec& spec) {
  Controls c;
  c.thrust = {step % 90 < 45 ? spec.thrust.max : -0.5 * spec.thrust.max, 0.0, 0.2};
  if (step % 25 == 3) c.add_balloons = 2;
  if (step % 40 == 17) c.release_balloons = 1;
  return c;
}

void step_script(Backend& b, const SceneSpec& spec, int from, int to) {
  for (int i = from; i < to; ++i) {
    if (i == 50) {  // a slider moved
      SceneSpec live = spec;
      live.balloons.lift *= 1.3;
      live.strings.stiffness *= 2.0;
      live.curtains.damping *= 3.0;
      b.update_params(live);
    }
    b.step(spec.dt, script(i, spec));
  }
}

// Hashes after every 10th step from `from` to `to`.
std::vector<uint64_t> trace(Backend& b, const SceneSpec& spec, int from, int to) {
  std::vector<uint64_t> out;
  for (int i = from; i < to; i += 10) {
    step_script(b, spec, i, i + 10);
    out.push_back(b.state_hash());
  }
  return out;
}

struct Case {
  std::string backend;
  std::string scene;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.backend << " " << c.scene; }

SceneSpec scene(const std::string& name) {
  if (name == "up") {
    SceneSpec s = up_scene();
    s.balloons.count = 60;  // the up scene's parts (curtains, 7-particle strings) at a test's size
    return s;
  }
  return name == "curtain" ? curtain_scene() : seed_scene();
}

class StateRestore : public testing::TestWithParam<Case> {};

TEST_P(StateRestore, TwoRunsGiveTheSameHashes) {
  const SceneSpec spec = scene(GetParam().scene);
  auto a = make_backend(GetParam().backend), b = make_backend(GetParam().backend);
  a->build(spec);
  b->build(spec);
  EXPECT_EQ(trace(*a, spec, 0, 120), trace(*b, spec, 0, 120));
}

TEST_P(StateRestore, SaveRestoreContinueEqualsUninterrupted) {
  const SceneSpec spec = scene(GetParam().scene);
  const int k = 70;  // after the live parameter change, between adds and releases
  auto whole = make_backend(GetParam().backend);
  whole->build(spec);
  step_script(*whole, spec, 0, k);
  const uint64_t at_k = whole->state_hash();
  const std::vector<uint8_t> saved = whole->save_state();
  EXPECT_EQ(whole->state_hash(), at_k) << "saving changed the state";
  const std::vector<uint64_t> expected = trace(*whole, spec, k, k + 90);

  // Into a fresh backend that was never built.
  auto fresh = make_backend(GetParam().backend);
  fresh->restore_state(saved);
  EXPECT_EQ(fresh->state_hash(), at_k);
  EXPECT_DOUBLE_EQ(fresh->time(), k * spec.dt);
  EXPECT_EQ(trace(*fresh, spec, k, k + 90), expected);

  // Into the same backend, which went on meanwhile: a rewind.
  whole->restore_state(saved);
  EXPECT_EQ(whole->state_hash(), at_k);
  EXPECT_EQ(trace(*whole, spec, k, k + 90), expected);
}

TEST_P(StateRestore, TheRestoredWorldLooksTheSame) {
  const SceneSpec spec = scene(GetParam().scene);
  auto a = make_backend(GetParam().backend);
  a->build(spec);
  step_script(*a, spec, 0, 40);
  auto b = make_backend(GetParam().backend);
  b->restore_state(a->save_state());
  WorldSnapshot sa, sb;
  a->snapshot(sa);
  b->snapshot(sb);
  ASSERT_EQ(sa.balloons.size(), sb.balloons.size());
  for (size_t i = 0; i < sa.balloons.size(); ++i) {
    EXPECT_EQ(sa.balloons[i].position, sb.balloons[i].position);
    EXPECT_EQ(sa.balloons[i].attached, sb.balloons[i].attached);
  }
  EXPECT_EQ(sa.string_points, sb.string_points);
  EXPECT_EQ(sa.house_position, sb.house_position);
  EXPECT_EQ(a->stats().balloons_attached, b->stats().balloons_attached);
  EXPECT_EQ(a->stats().balloons_free, b->stats().balloons_free);
}

TEST_P(StateRestore, BytesThatAreNotAStateAreRefusedAndChangeNothing) {
  const SceneSpec spec = scene(GetParam().scene);
  auto b = make_backend(GetParam().backend);
  b->build(spec);
  step_script(*b, spec, 0, 20);
  const uint64_t before = b->state_hash();
  std::vector<uint8_t> saved = b->save_state();
  std::vector<uint8_t> truncated(saved.begin(), saved.begin() + saved.size() / 2);
  EXPECT_THROW(b->restore_state(truncated), StateError);
  EXPECT_THROW(b->restore_state({}), StateError);
  std::vector<uint8_t> foreign = saved;
  foreign[0] ^= 0xff;  // not this backend's tag
  EXPECT_THROW(b->restore_state(foreign), StateError);
  EXPECT_EQ(b->state_hash(), before);
  // The other backend's state is not this one's.
  auto other = make_backend(other_backend(GetParam().backend));
  other->build(spec);
  EXPECT_THROW(b->restore_state(other->save_state()), StateError);
  EXPECT_EQ(b->state_hash(), before);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, StateRestore,
                         testing::Values(Case{"custom", "seed"}, Case{"custom", "up"},
                                         Case{"custom", "curtain"}, Case{"bullet", "seed"},
                                         Case{"bullet", "up"}, Case{"bullet", "curtain"}),
                         [](const testing::TestParamInfo<Case>& i) {
                           return i.param.backend + "_" + i.param.scene;
                         });

}  // namespace
}  // namespace lahaut
