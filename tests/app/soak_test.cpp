// The soak: the up scene flown for a long time with everything a user does to it. Balloons are
// added and released all the time (one every half second: ten seconds of adding, ten of
// releasing), the motor fires for ten seconds of every twenty (left and right in turn), and the
// backend is switched (the same scene rebuilt on the other one) at regular intervals. After every
// step: no divergence, and the balloons attached and in flight are what the controls say. The
// resident memory may not grow beyond a bound once both backends have run.
//
// Short by default (60 simulated seconds, a switch every 15); LAHAUT_SOAK_SECONDS=S flies S
// seconds with a switch every min(300, S / 4). It prints one line "SOAK {...}" of figures (the
// ones docs/robustness.md reports), also written to the file LAHAUT_SOAK_REPORT when set.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "physics/backend.hpp"
#include "physics/scene_toml.hpp"
#include "sim/process_memory.hpp"
#include "sim/simulation.hpp"

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer keeps freed memory in a quarantine (256 MiB by default) before reusing it, so
// under the asan preset the resident memory would grow with every world rebuilt until the
// quarantine filled, whatever the program did. A small quarantine keeps the bound meaningful
// there (the leak checker watches for what is never freed).
extern "C" const char* __asan_default_options() { return "quarantine_size_mb=4"; }
#endif

namespace {

using namespace lahaut;

constexpr double kMiB = 1024.0 * 1024.0;
// Growth of the resident memory allowed after both backends have run once (a world rebuilt on
// every switch that leaked would add tens of MiB each time).
constexpr double kGrowthBoundMiB = 48.0;

double soak_seconds() {
  const char* env = std::getenv("LAHAUT_SOAK_SECONDS");
  const double s = env ? std::atof(env) : 0.0;
  return s > 0.0 ? s : 60.0;
}

TEST(Soak, UpSceneWithBalloonsMotorAndBackendSwitches) {
  const double seconds = soak_seconds();
  const double switch_every = std::min(300.0, seconds / 4.0);
  SceneSpec spec = resolve_scene("up");
  const double dt = spec.dt;
  const long steps = std::lround(seconds / dt);
  const long switch_steps = std::max(1L, std::lround(switch_every / dt));
  const long every = std::max(1L, std::lround(0.5 / dt));     // one balloon per half second
  const long cycle = std::max(2L, std::lround(20.0 / dt));    // ten seconds adding, ten releasing
  const double lifetime = spec.balloons.free_lifetime;

  const auto wall0 = std::chrono::steady_clock::now();
  Simulation sim(spec, "custom");
  const uint64_t rss_start = resident_bytes();
  // Peaks of the resident memory while each backend ran once (the base), and afterwards.
  uint64_t rss_base = rss_start, rss_later = 0;
  long added = 0, released = 0, switches = 0, divergences = 0, count_errors = 0;
  int attached = spec.balloons.count;
  std::deque<double> release_times;  // of balloons still in flight, by the controls

  for (long i = 0; i < steps; ++i) {
    const double t = i * dt;
    if (i > 0 && i % switch_steps == 0) {
      sim.set_backend(lahaut::other_backend(sim.backend_name()));
      ++switches;
      attached = spec.balloons.count;
      release_times.clear();
    }
    const long in_cycle = i % cycle;
    if (in_cycle % every == every - 1) {
      if (in_cycle < cycle / 2) {
        sim.add_balloons(1);
        ++added, ++attached;
      } else if (attached > 0) {
        sim.release_balloons(1);
        ++released, --attached;
        release_times.push_back(t);
      }
    }
    const bool motor = in_cycle >= cycle / 4 && in_cycle < 3 * cycle / 4;
    const double side = (i / cycle) % 2 == 0 ? 1.0 : -1.0;
    sim.set_thrust(motor ? Vec3{side * spec.thrust.max, 0.0, 0.0} : Vec3{0.0});

    sim.step();
    const StepStats st = sim.stats();
    if (st.diverged) {
      ++divergences;
      ADD_FAILURE() << "diverged at t = " << sim.time() << " on " << sim.backend_name() << ": "
                    << st.divergence;
      break;
    }
    // In flight: released within the lifetime (a step either side of the boundary may count).
    const double now = t + dt;
    while (!release_times.empty() && now - release_times.front() > lifetime + 2.0 * dt)
      release_times.pop_front();
    const long surely = std::count_if(release_times.begin(), release_times.end(),
                                      [&](double r) { return now - r < lifetime - 2.0 * dt; });
    const bool counts_ok = st.balloons_attached == attached && st.balloons_free >= surely &&
                           st.balloons_free <= static_cast<long>(release_times.size());
    if (!counts_ok && ++count_errors <= 5)
      ADD_FAILURE() << "t = " << now << " on " << sim.backend_name() << ": " << st.balloons_attached
                    << " attached, " << st.balloons_free << " free; the controls say " << attached
                    << " attached, " << surely << " to " << release_times.size() << " free";
    if (i % 300 == 0 || i % switch_steps == switch_steps - 1) {
      uint64_t& peak = switches < 2 ? rss_base : rss_later;
      peak = std::max(peak, resident_bytes());
    }
  }
  const uint64_t rss_end = resident_bytes();
  rss_later = std::max(rss_later, rss_end);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  nlohmann::json j;
  j["simulated_seconds"] = steps * dt;
  j["wall_seconds"] = wall;
  j["steps"] = steps;
  j["rss_start_mib"] = rss_start / kMiB;
  j["rss_peak_first_two_segments_mib"] = rss_base / kMiB;
  j["rss_peak_after_mib"] = rss_later / kMiB;
  j["rss_end_mib"] = rss_end / kMiB;
  j["peak_resident_mib"] = peak_resident_bytes() / kMiB;
  j["balloons_added"] = added;
  j["balloons_released"] = released;
  j["backend_switches"] = switches;
  j["divergences"] = divergences;
  j["count_mismatches"] = count_errors;
  std::cout << "SOAK " << j.dump() << "\n";
  if (const char* file = std::getenv("LAHAUT_SOAK_REPORT")) std::ofstream(file) << j.dump(2) << "\n";

  EXPECT_EQ(divergences, 0);
  EXPECT_EQ(count_errors, 0);
  EXPECT_GE(switches, 3);
  EXPECT_GT(added, 0);
  EXPECT_GT(released, 0);
  ASSERT_GT(rss_base, 0u);
  EXPECT_LT((static_cast<double>(rss_later) - static_cast<double>(rss_base)) / kMiB, kGrowthBoundMiB)
      << "resident memory grew from a peak of " << rss_base / kMiB << " MiB to " << rss_later / kMiB;
}

}  // namespace
