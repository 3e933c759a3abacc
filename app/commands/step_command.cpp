// `lahaut step`: steps a scene headless and prints its summary (or JSON, or a CSV per step).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands/commands.hpp"
#include "commands/scene_options.hpp"
#include "physics/scene_error.hpp"
#include "sim/run_summary.hpp"

namespace lahaut::cli {

namespace {

struct StepOptions {
  SceneOptions scene;
  double seconds = 10.0;
  std::string csv;
  bool json = false;
};

void write_csv_header(std::ostream& out) {
  out << "time,house_x,house_y,house_z,house_vx,house_vy,house_vz,balloons_attached,balloons_free,"
         "max_string_stretch,max_penetration,kinetic_energy,step_ms\n";
}

void write_csv_row(std::ostream& out, const Simulation& sim) {
  const StepStats s = sim.stats();
  const WorldSnapshot& w = sim.snapshot();
  out << sim.time() << ',' << w.house_position.x << ',' << w.house_position.y << ',' << w.house_position.z << ','
      << w.house_velocity.x << ',' << w.house_velocity.y << ',' << w.house_velocity.z << ',' << s.balloons_attached
      << ',' << s.balloons_free << ',' << s.max_string_stretch << ',' << s.max_penetration << ','
      << s.kinetic_energy << ',' << s.step_ms << '\n';
}

void print_summary(const nlohmann::json& j) {
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "scene " << j["scene"].get<std::string>() << " on " << j["backend"].get<std::string>() << ": "
            << j["steps"] << " steps of " << j["dt"].get<double>() << " s (" << j["sim_seconds"].get<double>()
            << " s simulated), " << j["wall_ms_per_step"].get<double>() << " ms per step (median)\n"
            << "  house altitude " << j["house_altitude"].get<double>() << ", balloons attached "
            << j["balloons_attached"] << ", free " << j["balloons_free"] << "\n"
            << "  max string stretch " << 100.0 * j["max_string_stretch"].get<double>() << " %, max penetration "
            << j["max_penetration"].get<double>() << " (" << 100.0 * j["max_penetration_ratio"].get<double>()
            << " % of the radius)\n"
            << "  state hash " << j["state_hash"].get<std::string>() << "\n";
  if (j["diverged"].get<bool>()) std::cout << "  DIVERGED: " << j["divergence"].get<std::string>() << "\n";
}

}  // namespace

void add_step_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<StepOptions>();
  CLI::App* cmd = app.add_subcommand("step", "step a scene headless and print its summary");
  add_scene_options(*cmd, opts->scene, "seed");
  cmd->add_option("--seconds", opts->seconds, "simulated seconds")->check(CLI::Range(0.0, 1e7))->capture_default_str();
  cmd->add_option("--csv", opts->csv, "write one row per step to this file");
  cmd->add_flag("--json", opts->json, "print one JSON object instead of the summary");
  cmd->callback([opts, &exit_code] {
    const SceneSpec spec = load_scene(opts->scene);
    std::ofstream csv;
    if (!opts->csv.empty()) {
      csv.open(opts->csv);
      if (!csv) throw SceneError(opts->csv + ": cannot write the CSV file");
      csv << std::setprecision(9);
      write_csv_header(csv);
    }
    Simulation sim(spec, opts->scene.backend);
    RunSummary summary;
    const long steps = std::lround(opts->seconds / spec.dt);
    for (long i = 0; i < steps && !sim.diverged(); ++i) {
      sim.step();
      summary.observe(sim.stats());
      if (csv.is_open()) write_csv_row(csv, sim);
    }
    const nlohmann::json j = summary.to_json(sim);
    if (opts->json)
      std::cout << j.dump(2) << "\n";
    else
      print_summary(j);
    if (sim.diverged()) {
      std::cerr << "lahaut step: the simulation diverged: " << sim.stats().divergence << "\n";
      exit_code = kDiverged;
    }
  });
}

}  // namespace lahaut::cli
