// `lahaut step`: steps a scene headless and prints its summary (or JSON, or a CSV per step).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include "commands/commands.hpp"
#include "commands/pending_file.hpp"
#include "commands/scene_options.hpp"
#include "commands/start_simulation.hpp"
#include "physics/scene_error.hpp"
#include "sim/run_summary.hpp"
#include "sim/state_file.hpp"

namespace lahaut::cli {

namespace {

struct StepOptions {
  SceneOptions scene;
  double seconds = 10.0;
  std::string csv;
  bool json = false;
  bool balloon_positions = false;  // --json: every balloon's centre too (what an export is checked against)
  std::string save_state;  // written after the run
  std::string load_state;  // the run starts from it instead of a new scene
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
            << "  max string penetration " << 100.0 * j["max_string_penetration"].get<double>()
            << " % of the string radius (strings.collide " << j["strings_collide"].get<std::string>() << ")\n"
            << "  state hash " << j["state_hash"].get<std::string>() << "\n";
  if (!j["diverged"].get<bool>() && !j["within_bounds"].get<bool>())
    std::cout << "  OUTSIDE THE ACCURACY BOUNDS: " << j["bounds_exceeded"].get<std::string>()
              << " (overlap 5% of a radius, stretch 2%)\n";
  if (j["diverged"].get<bool>()) std::cout << "  DIVERGED: " << j["divergence"].get<std::string>() << "\n";
}

}  // namespace

void add_step_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<StepOptions>();
  CLI::App* cmd = app.add_subcommand("step", "step a scene headless and print its summary");
  add_scene_options(*cmd, opts->scene, "seed");
  cmd->add_option("--seconds", opts->seconds, "simulated seconds")->check(in_range(0.0, 1e7))->capture_default_str();
  cmd->add_option("--csv", opts->csv, "write one row per step to this file");
  cmd->add_flag("--json", opts->json, "print one JSON object instead of the summary");
  cmd->add_flag("--balloon-positions", opts->balloon_positions,
                "with --json: add balloon_positions, every balloon's centre [x, y, z] in the snapshot's order, and house_size");
  cmd->add_option("--save-state", opts->save_state,
                  "write the whole state to this file after the run (--load-state continues it)");
  cmd->add_option("--load-state", opts->load_state,
                  "start from a state written by --save-state (its scene and backend) and step --seconds more");
  cmd->callback([opts, cmd, &exit_code] {
    const std::unique_ptr<Simulation> started = start_simulation(opts->scene, opts->load_state, *cmd);
    Simulation& sim = *started;
    const long steps = step_count(opts->seconds, sim.spec());
    std::optional<PendingStream> csv;  // renamed onto --csv only once complete
    if (!opts->csv.empty()) {
      csv.emplace(opts->csv);
      csv->out() << std::setprecision(9);
      write_csv_header(csv->out());
    }
    RunSummary summary;
    for (long i = 0; i < steps && !sim.diverged(); ++i) {
      sim.step();
      if (csv) write_csv_row(csv->out(), sim);
    }
    if (csv) csv->commit();
    if (!opts->save_state.empty()) write_state_file(opts->save_state, sim.save_state());
    nlohmann::json j = summary.to_json(sim);
    if (opts->balloon_positions) {
      nlohmann::json list = nlohmann::json::array();
      for (const BalloonView& b : sim.snapshot().balloons) list.push_back({b.position.x, b.position.y, b.position.z});
      j["balloon_positions"] = std::move(list);
      const glm::vec3 size = sim.snapshot().house_size;
      j["house_size"] = {size.x, size.y, size.z};
    }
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
