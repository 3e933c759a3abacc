// `lahaut bench`: headless timing of one scene on one or both backends: median and p95 ms per
// step after a warm-up, steps per second, resident memory, accuracy and the state hash.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <iostream>
#include <optional>

#include "commands/commands.hpp"
#include "commands/pending_file.hpp"
#include "commands/scene_options.hpp"
#include "physics/scene_error.hpp"
#include "sim/process_memory.hpp"
#include "sim/run_summary.hpp"

namespace lahaut::cli {

namespace {

constexpr const char* kBoth = "both";  // every offered backend, one after the other

std::string join(const std::vector<std::string>& names, const std::string& sep) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : sep) + n;
  return s;
}

struct BenchOptions {
  SceneOptions scene;
  std::string which = backend_names().front();
  int steps = 600;
  int warmup = 60;
  bool json = false;
  std::string csv;
  bool with_plain = false;  // also run the references (bullet-plain, the untuned Bullet)
  int threads = 1;          // threads a backend step may use (the custom backend: 1 or 2)
};

nlohmann::json bench_one(const SceneSpec& spec, const std::string& backend, const BenchOptions& o,
                         std::ostream* csv) {
  const uint64_t rss_before = resident_bytes();
  Simulation sim(spec, backend);
  // Simulation hands out its backend read-only; the thread count is no state of the world (the
  // custom backend's results do not depend on it), so it is set here, once, before any step.
  const_cast<Backend&>(sim.backend()).set_threads(o.threads);
  for (int i = 0; i < o.warmup && !sim.diverged(); ++i) sim.step();
  RunSummary summary;
  std::vector<double> ms, cpu, whole;
  ms.reserve(o.steps), cpu.reserve(o.steps), whole.reserve(o.steps);
  for (int i = 0; i < o.steps && !sim.diverged(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    sim.step();
    whole.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    const StepStats s = sim.stats();
    cpu.push_back(s.step_cpu_ms);
    ms.push_back(s.step_ms);
    if (csv) *csv << backend << ',' << i << ',' << s.step_ms << ',' << s.max_string_stretch << ',' << s.max_penetration_ratio << '\n';
  }
  nlohmann::json j = summary.to_json(sim);
  const double med = median(ms);
  j["measured_steps"] = ms.size();
  j["warmup"] = o.warmup;
  j["median_ms"] = med;
  j["p95_ms"] = percentile(ms, 0.95);
  // The backend's step in CPU time of the stepping thread (a loaded machine inflates it less).
  j["cpu_median_ms"] = median(cpu);
  // The means: what the steps cost together (the median leaves out a cost that falls on a few
  // steps, as the rolling string measure's on one step in four); steps per second from the mean.
  const double mean = ms.empty() ? 0.0 : std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  j["mean_ms"] = mean;
  j["cpu_mean_ms"] = cpu.empty() ? 0.0 : std::accumulate(cpu.begin(), cpu.end(), 0.0) / cpu.size();
  j["steps_per_second"] = mean > 0.0 ? 1000.0 / mean : 0.0;
  // The whole Simulation::step: the backend's step, its snapshot, the flock and the exhaust (what
  // one step costs a caller such as the Python module; median_ms is the backend's step alone).
  j["sim_step_median_ms"] = median(whole);
  j["resident_mb"] = resident_bytes() / 1048576.0;
  j["world_mb"] = (resident_bytes() > rss_before ? resident_bytes() - rss_before : 0) / 1048576.0;
  j["peak_resident_mb"] = peak_resident_bytes() / 1048576.0;
  j["balloons"] = spec.balloons.count;
  j["threads"] = o.threads;
  j["threads_used"] = sim.backend().threads();  // the custom backend keeps a small scene to one
  return j;
}

void print_row(const nlohmann::json& j) {
  std::cout << std::fixed << std::setprecision(3) << std::setw(7) << j["backend"].get<std::string>() << "  median "
            << j["median_ms"].get<double>() << " ms (cpu " << j["cpu_median_ms"].get<double>() << ")  mean "
            << j["mean_ms"].get<double>() << " ms  p95 " << j["p95_ms"].get<double>() << " ms  "
            << std::setprecision(1) << j["steps_per_second"].get<double>() << " steps/s  rss "
            << j["resident_mb"].get<double>() << " MB  stretch " << std::setprecision(3)
            << 100.0 * j["max_string_stretch"].get<double>() << " %  penetration "
            << 100.0 * j["max_penetration_ratio"].get<double>() << " % r  string penetration "
            << 100.0 * j["max_string_penetration"].get<double>() << " % rs  hash " << j["state_hash"].get<std::string>()
            << (j["diverged"].get<bool>() ? "  DIVERGED" : "") << "\n";
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "time a scene headless on one or both backends");
  add_scene_options(*cmd, o->scene, "seed");
  cmd->remove_option(cmd->get_option("--backend"));
  // The names come from the backend registry: the offered ones, "both" for those, and the
  // references (bullet-plain: Bullet untuned).
  std::vector<std::string> choices = backend_names();
  choices.push_back(kBoth);
  for (const std::string& ref : reference_backend_names()) choices.push_back(ref);
  cmd->add_option("--backend", o->which,
                  join(backend_names(), ", ") + " or " + kBoth + " (or " + join(reference_backend_names(), ", ") +
                      ": untuned, for reference)")
      ->check(CLI::IsMember(choices))
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "measured steps")->check(in_range(1, 10000000))->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "steps run before measuring")->check(in_range(0, 10000000))->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads a step may use (custom: 1 or 2, the second only for scenes of 4,000 balloons or more: threads_used says)")
      ->check(in_range(1, 2))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--csv", o->csv, "write backend, step, ms, stretch, penetration per measured step");
  cmd->add_flag("--with-plain", o->with_plain,
                "also run " + join(reference_backend_names(), ", ") +
                    " (Bullet with its defaults) and print its ratio to " + reference_of(reference_backend_names()[0]));
  cmd->callback([o, &exit_code] {
    // Backends run one after the other: the estimate is for the larger one that runs.
    o->scene.estimate_for = o->which == "custom" && !o->with_plain ? "custom" : "bullet";
    const SceneSpec spec = load_scene(o->scene);
    limit_memory(o->scene);  // after the up-front refusal: a later allocation fails with one line
    std::optional<PendingStream> csv;  // renamed onto --csv only once complete
    if (!o->csv.empty()) {
      csv.emplace(o->csv);
      csv->out() << "backend,step,ms,max_string_stretch,max_penetration_ratio\n";
    }
    std::vector<std::string> backends;
    if (o->which == kBoth) backends = backend_names();
    else backends = {o->which};
    if (o->with_plain)  // each reference next to the backend it is the baseline of: both are needed for the ratio
      for (const std::string& ref : reference_backend_names())
        for (const std::string& b : {reference_of(ref), ref})
          if (std::find(backends.begin(), backends.end(), b) == backends.end()) backends.push_back(b);
    nlohmann::json out;
    out["scene"] = spec.name;
    out["steps"] = o->steps;
    out["warmup"] = o->warmup;
    out["backends"] = nlohmann::json::object();
    for (const auto& b : backends) {
      nlohmann::json r = bench_one(spec, b, *o, csv ? &csv->out() : nullptr);
      if (!o->json) print_row(r);
      if (r["diverged"].get<bool>()) exit_code = kDiverged;
      out["backends"][b] = std::move(r);
    }
    // The ratios: the second offered backend over the first (bullet/custom), each reference over
    // its backend (bullet-plain/bullet). The JSON keys stay as they were named first.
    const std::vector<std::string> offered = backend_names();
    const auto ratio = [&](const std::string& a, const std::string& b, const std::string& key) {
      if (!out["backends"].contains(a) || !out["backends"].contains(b)) return;
      const double ma = out["backends"][a]["median_ms"], mb = out["backends"][b]["median_ms"];
      out[key] = mb > 0.0 ? ma / mb : 0.0;
      if (!o->json) std::cout << a << "/" << b << " time ratio " << std::setprecision(2) << out[key].get<double>() << "\n";
    };
    ratio(offered[1], offered[0], offered[1] + "_over_" + offered[0]);
    for (const std::string& ref : reference_backend_names()) {
      const std::string of = reference_of(ref);
      ratio(ref, of, ref.substr(ref.find('-') + 1) + "_over_" + of);  // bullet-plain: "plain_over_bullet"
    }
    if (csv) csv->commit();
    if (o->json) std::cout << out.dump(2) << "\n";
  });
}

}  // namespace lahaut::cli
