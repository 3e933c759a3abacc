// Google Benchmark microbenchmarks of the custom solver's hot kernels on the `film` scene (and
// the flock beside it): the broad phase, the three contact sweeps, the strings awake and asleep,
// a whole balloon substep, the curtains and the flock. Each kernel runs on a copy of the state
// the film canopy reaches after two seconds, so the numbers are those of a real canopy.
// Run: build/<dir>/bench/lahaut_microbench [--benchmark_filter=Contacts]
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "anim/flock.hpp"
#include "custom/custom_backend.hpp"
#include "custom/spatial_hash.hpp"
#include "scenes/scenes.hpp"

namespace lahaut {
namespace {

// The film scene (or `count` of its balloons) stepped for two seconds, built once per count.
const CustomBackend& film(int count) {
  static std::vector<std::pair<int, std::unique_ptr<CustomBackend>>> cache;
  for (auto& [n, b] : cache)
    if (n == count) return *b;
  SceneSpec s = film_scene();
  s.balloons.count = count;
  s.strings.sleep_age = 1e9;  // keep every string awake: the strings' worst case
  auto b = std::make_unique<CustomBackend>();
  b->build(s);
  for (int i = 0; i < 120; ++i) b->step(s.dt, {});
  cache.emplace_back(count, std::move(b));
  return *cache.back().second;
}

void counts(benchmark::internal::Benchmark* b) {
  for (int n : {1000, 10297, 20622}) b->Arg(n);
}

// The slots' state, copied so that a kernel can run on it again and again.
struct Slots {
  explicit Slots(const CustomBackend& b)
      : solver(b.solver()),
        tethered(solver.slots(), 1),
        p(solver.slot_positions()),
        v(solver.slot_velocities()),
        ls(solver.slot_small_offsets()) {}
  const custom::BalloonSolver& solver;
  std::vector<uint8_t> tethered;  // the film's balloons are all attached
  std::vector<Vec3> p, v, ls;
};

void BM_BroadPhase(benchmark::State& state) {
  const CustomBackend& b = film(static_cast<int>(state.range(0)));
  const auto& s = b.solver();
  std::vector<Vec3> c;
  std::vector<double> r;
  for (int i = 0; i < s.slots(); ++i) {
    c.push_back(s.slot_positions()[i]);
    c.push_back(s.slot_positions()[i] + s.slot_small_offsets()[i]);
    r.push_back(s.slot_big_radii()[i]);
    r.push_back(s.slot_small_radii()[i]);
  }
  custom::SpatialHash grid;
  std::vector<custom::SpherePair> out;
  for (auto _ : state) {
    grid.find_pairs(c, r, custom::BalloonSolver::kSkin * 0.336, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["spheres"] = static_cast<double>(c.size());
  state.counters["pairs"] = static_cast<double>(out.size());
}
BENCHMARK(BM_BroadPhase)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_ContactListBuild(benchmark::State& state) {
  const CustomBackend& b = film(static_cast<int>(state.range(0)));
  const auto& s = b.solver();
  custom::ContactList list;
  for (auto _ : state)
    list.build(s.slots(), s.slot_positions().data(), s.slot_small_offsets().data(),
               s.slot_big_radii().data(), s.slot_small_radii().data(),
               custom::BalloonSolver::kSkin * 0.336);
  state.counters["candidates"] = list.size();
}
BENCHMARK(BM_ContactListBuild)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_ContactsVelocitySweep(benchmark::State& state) {
  Slots s(film(static_cast<int>(state.range(0))));
  for (auto _ : state)
    for (int g = 0; g < custom::ContactList::kGroups; ++g)
      s.solver.contacts().solve_velocities(g, s.p.data(), s.v.data(), s.ls.data(), 0.0);
  state.counters["candidates"] = s.solver.contacts().size();
}
BENCHMARK(BM_ContactsVelocitySweep)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_ContactsPositionSweep(benchmark::State& state) {
  Slots s(film(static_cast<int>(state.range(0))));
  for (auto _ : state)
    for (int g = 0; g < custom::ContactList::kGroups; ++g)
      s.solver.contacts().project_positions(g, s.p.data(), s.v.data(), s.ls.data(),
                                            s.tethered.data(), 1.0 / 60.0);
  state.counters["candidates"] = s.solver.contacts().size();
}
BENCHMARK(BM_ContactsPositionSweep)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_ContactsMeasure(benchmark::State& state) {
  Slots s(film(static_cast<int>(state.range(0))));
  for (auto _ : state)
    for (int g = 0; g < custom::ContactList::kGroups; ++g) {
      const custom::ContactMeasure m =
          s.solver.contacts().measure(g, s.p.data(), s.ls.data(), s.solver.slot_big_radii().data(),
                                      s.solver.slot_small_radii().data());
      benchmark::DoNotOptimize(m);
    }
}
BENCHMARK(BM_ContactsMeasure)->Apply(counts)->Unit(benchmark::kMicrosecond);

// One whole balloon substep (forces, velocity sweep, world constraints, move, two projection
// sweeps, axes) on a copy of the solver.
void BM_BalloonSubstep(benchmark::State& state) {
  const CustomBackend& b = film(static_cast<int>(state.range(0)));
  custom::BalloonSolver solver = b.solver();
  const custom::HouseFrame house{b.house().p, b.house().v, b.spec().house.size, b.spec().ground.height};
  const double h = b.spec().dt;
  for (auto _ : state) {
    solver.solve_velocities(b.spec(), house, h);
    solver.project_positions(house, h);
  }
  state.counters["rebuilds"] = static_cast<double>(solver.rebuilds() - b.solver().rebuilds());
}
BENCHMARK(BM_BalloonSubstep)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_StringsAwake(benchmark::State& state) {
  const CustomBackend& b = film(static_cast<int>(state.range(0)));
  custom::StringSet strings = b.strings();
  for (auto _ : state) strings.step(b.spec().dt, b.spec().gravity, b.house(), b.balloons());
  state.counters["awake"] = strings.awake_count();
}
BENCHMARK(BM_StringsAwake)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_StringsAsleep(benchmark::State& state) {
  const CustomBackend& b = film(static_cast<int>(state.range(0)));
  custom::StringSet strings = b.strings();
  for (int s = 0; s < strings.size(); ++s) {
    strings.awake[s] = 0;
    strings.sleep_rel[s] = b.balloons().knot(s) - b.balloons().anchor_world(s, b.house().p);
  }
  custom::HouseState still = b.house();
  still.accel = Vec3{0.0};
  // Balloons at rest relative to the house, so that none wakes.
  custom::BalloonSet balloons = b.balloons();
  for (auto& v : balloons.v) v = still.v;
  for (auto _ : state) strings.step(b.spec().dt, b.spec().gravity, still, balloons);
  state.counters["awake"] = strings.awake_count();
}
BENCHMARK(BM_StringsAsleep)->Apply(counts)->Unit(benchmark::kMicrosecond);

void BM_Curtains(benchmark::State& state) {
  SceneSpec s = state.range(0) == 0 ? film_scene() : seed_scene();
  custom::CurtainSet curtains;
  curtains.build(s.curtains, s.house.position);
  Vec3 p0 = s.house.position;
  for (auto _ : state) {
    const Vec3 p1 = p0 + Vec3{0.01, 0.02, 0.0};  // the house flying: the wind on the cloth
    curtains.step(s.dt, p0, p1, s.air.wind);
    p0 = p1;
  }
  state.SetLabel(state.range(0) == 0 ? "film: 2 x 10 x 10" : "seed: 2 x 12 x 12");
}
BENCHMARK(BM_Curtains)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Flock(benchmark::State& state) {
  const CustomBackend& b = film(10297);
  std::vector<anim::Sphere> balloons;
  for (int i = 0; i < b.balloons().size(); ++i)
    balloons.push_back({glm::vec3(b.balloons().p[i]), static_cast<float>(b.balloons().radius[i])});
  anim::FlockSpec spec;
  spec.count = static_cast<int>(state.range(0));
  spec.centre = glm::vec3(b.house().p) + glm::vec3(0.0f, 8.0f, 0.0f);
  anim::Flock flock(spec);
  anim::FlockInputs in;
  in.house_position = glm::vec3(b.house().p);
  in.house_size = glm::vec3(b.spec().house.size);
  in.balloons = balloons;
  for (auto _ : state) flock.step(1.0f / 60.0f, in);
  state.counters["birds"] = flock.size();
}
BENCHMARK(BM_Flock)->Arg(20)->Arg(200)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lahaut
