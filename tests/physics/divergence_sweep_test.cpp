// The divergence sweep: string stiffness, damping, the timestep and the lift, each over many
// orders of magnitude around the seed scene (balloons, strings, curtains, a free house), and
// corners where all are extreme at once, on both backends. After every step of every run, either
// the world is sound (every position and speed finite and within the bounds, strings within
// kMaxStringStretch of their length) or the backend says it diverged, naming the part and the
// parameters. Whatever happens, the snapshot a renderer would draw is finite.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "backend.hpp"
#include "divergence.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// Sound means within these (both backends' own bounds are tighter or equal).
constexpr double kBoundDistance = 1e7;
constexpr double kBoundSpeed = 1e4;
constexpr int kSteps = 90;

struct Params {
  double stiffness, damping, dt, lift;
};

std::vector<Params> sweep() {
  const Params base{300.0, 8.0, 1.0 / 60.0, 1.0};
  std::vector<Params> out;
  for (double k : {1e-3, 1e-1, 1e1, 1e3, 1e5, 1e7, 1e9, 1e12}) out.push_back({k, base.damping, base.dt, base.lift});
  for (double d : {0.0, 1e-3, 1e-1, 1e1, 1e3, 1e6}) out.push_back({base.stiffness, d, base.dt, base.lift});
  for (double h : {1e-4, 1e-3, 1e-2, 0.1, 0.5, 2.0}) out.push_back({base.stiffness, base.damping, h, base.lift});
  for (double l : {0.0, 1e-3, 1e-1, 1e1, 1e3, 1e6}) out.push_back({base.stiffness, base.damping, base.dt, l});
  for (double k : {1e-3, 1e12})
    for (double d : {0.0, 1e6})
      for (double h : {1e-4, 2.0})
        for (double l : {0.0, 1e6}) out.push_back({k, d, h, l});
  return out;
}

SceneSpec scene_for(const Params& p) {
  SceneSpec s = seed_scene();
  s.balloons.count = 10;
  s.strings.stiffness = p.stiffness;
  s.strings.damping = p.damping;
  s.curtains.stiffness = s.curtains.shear_stiffness = s.curtains.bend_stiffness = p.stiffness;
  s.curtains.damping = p.damping;
  s.dt = p.dt;
  s.balloons.lift = p.lift;
  return s;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool within(const glm::vec3& v, double bound) {
  return finite(v) && double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z <= bound * bound;
}

// "" when every drawn number is finite, else the first that is not.
std::string non_finite(const WorldSnapshot& s) {
  if (!finite(s.house_position) || !finite(s.house_velocity)) return "house";
  for (size_t i = 0; i < s.balloons.size(); ++i) {
    const BalloonView& b = s.balloons[i];
    const glm::quat& q = b.orientation;
    if (!finite(b.position) || !std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) ||
        !std::isfinite(q.z) || !std::isfinite(b.radius))
      return "balloon " + std::to_string(i);
  }
  for (const glm::vec3& p : s.string_points)
    if (!finite(p)) return "a string point";
  for (const CurtainView& c : s.curtains)
    for (const glm::vec3& p : c.points)
      if (!finite(p)) return "a curtain point";
  return "";
}

// "" when the snapshot is within the sound bounds, else what is not.
std::string out_of_bounds(const WorldSnapshot& s, const StepStats& st) {
  if (!within(s.house_position, kBoundDistance) || !within(s.house_velocity, kBoundSpeed)) return "house";
  for (const BalloonView& b : s.balloons)
    if (!within(b.position, kBoundDistance)) return "a balloon";
  for (const glm::vec3& p : s.string_points)
    if (!within(p, kBoundDistance)) return "a string point";
  for (const CurtainView& c : s.curtains)
    for (const glm::vec3& p : c.points)
      if (!within(p, kBoundDistance)) return "a curtain point";
  if (!std::isfinite(st.kinetic_energy)) return "the kinetic energy";
  if (!(st.max_string_stretch <= kMaxStringStretch)) return "the string stretch";
  return "";
}

std::string describe(const Params& p, const std::string& backend) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: stiffness %g, damping %g, dt %g, lift %g", backend.c_str(),
                p.stiffness, p.damping, p.dt, p.lift);
  return buf;
}

class DivergenceSweep : public testing::TestWithParam<std::string> {};

TEST_P(DivergenceSweep, EveryRunStaysSoundOrIsReportedDiverged) {
  const std::regex report(R"(^(house|balloon \d+|string \d+|curtain \d+|world|balloons|strings)[ :].*stiffness = .*dt = .*substeps = .*lift = )");
  int diverged_runs = 0, sound_runs = 0;
  for (const Params& p : sweep()) {
    const SceneSpec spec = scene_for(p);
    auto b = make_backend(GetParam());
    b->build(spec);
    WorldSnapshot snap;
    bool diverged = false;
    for (int i = 0; i < kSteps; ++i) {
      b->step(spec.dt, Controls{{0.3, 0.0, 0.0}, i == 10 ? 2 : 0, i == 40 ? 1 : 0});
      const StepStats st = b->stats();
      b->snapshot(snap);
      const std::string bad = non_finite(snap);
      ASSERT_EQ(bad, "") << describe(p, GetParam()) << ": step " << i << " hands the renderer a non-finite "
                         << bad << (st.diverged ? " (after diverging)" : "");
      if (st.diverged) {
        EXPECT_TRUE(std::regex_search(st.divergence, report))
            << describe(p, GetParam()) << ": the report does not name the part and the parameters: "
            << st.divergence;
        diverged = true;
        break;
      }
      const std::string out = out_of_bounds(snap, st);
      ASSERT_EQ(out, "") << describe(p, GetParam()) << ": step " << i << ": " << out
                         << " is out of bounds and the backend did not say it diverged";
    }
    (diverged ? diverged_runs : sound_runs) += 1;
    std::printf("  %s: %s\n", describe(p, GetParam()).c_str(),
                diverged ? b->stats().divergence.c_str() : "sound");
    if (diverged) {  // stepping a diverged world changes nothing and stays drawable
      const uint64_t h = b->state_hash();
      b->step(spec.dt, Controls{});
      EXPECT_EQ(b->state_hash(), h) << describe(p, GetParam());
      b->snapshot(snap);
      EXPECT_EQ(non_finite(snap), "") << describe(p, GetParam());
    }
  }
  std::printf("%s: %d runs sound, %d reported diverged\n", GetParam().c_str(), sound_runs, diverged_runs);
  EXPECT_GT(sound_runs, 0);
}

// A non-finite parameter is the surest way to blow a world up: it must be caught on the step it
// acts, and named.
TEST_P(DivergenceSweep, ANonFiniteLiftIsCaughtAndNamed) {
  SceneSpec spec = seed_scene();
  auto b = make_backend(GetParam());
  b->build(spec);
  b->step(spec.dt, Controls{});
  spec.balloons.lift = std::nan("");
  spec.balloons.buoyancy = std::nan("");
  b->update_params(spec);
  b->step(spec.dt, Controls{});
  b->step(spec.dt, Controls{});
  const StepStats st = b->stats();
  ASSERT_TRUE(st.diverged);
  EXPECT_NE(st.divergence.find("lift = nan"), std::string::npos) << st.divergence;
  WorldSnapshot snap;
  b->snapshot(snap);
  EXPECT_EQ(non_finite(snap), "");
}

INSTANTIATE_TEST_SUITE_P(BothBackends, DivergenceSweep, testing::ValuesIn(lahaut::backend_names()));

}  // namespace
}  // namespace lahaut
