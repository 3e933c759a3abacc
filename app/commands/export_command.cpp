// `lahaut export`: flies a scene headless and bakes the flight into one glTF 2.0 file (.glb or
// .gltf) that Blender, three.js and game engines open: the house, balloons, strings, curtains,
// birds, ground, camera and sun, sampled at --fps from the same fixed-step run (app/export/,
// docs/export.md). The file is written under a temporary name and renamed into place once
// complete (pending_file.hpp): a bad option, an unwritable path or a divergence leaves none.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "asset_io/asset_error.hpp"
#include "commands/commands.hpp"
#include "commands/pending_file.hpp"
#include "commands/scene_meshes.hpp"
#include "commands/scene_options.hpp"
#include "commands/start_simulation.hpp"
#include "export/export_meshes.hpp"
#include "export/flight.hpp"
#include "export/gltf_flight.hpp"
#include "physics/scene_error.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"
#include "sim/simulation.hpp"

namespace lahaut::cli {

namespace {

// A file past this is refused before the run: glTF's binary chunk holds at most 4 GiB, and no
// importer we test reads a file that size in reasonable time (docs/export.md's size options).
constexpr double kMaxExportBytes = 2.0 * 1024 * 1024 * 1024;

struct ExportOptions {
  SceneOptions scene;
  std::string out;
  double seconds = 10.0;
  std::optional<long> frames;
  double fps = 30.0;
  double scale = 1.0;
  bool script = false;
  bool boost = false;
  std::vector<double> motor;
  std::vector<std::string> bird_meshes;
  std::string strings = "all";
  std::optional<int> max_balloons;
  std::vector<std::string> add;  // TIME:COUNT
  std::string load_state;  // the flight starts from this saved state instead of a new scene
  int canopy_every = 1;
  int string_points = 8;
  bool json = false;
};

// --strings: all, none, or the N hero strings nearest the camera.
int strings_kept(const std::string& text) {
  if (text == "all") return -1;
  if (text == "none") return 0;
  size_t end = 0;
  long n = -1;
  try {
    n = std::stol(text, &end);
  } catch (const std::exception&) {
    end = 0;
  }
  if (end != text.size() || end == 0 || n < 0 || n > 100000000)
    throw SceneError("--strings: '" + text + "' is not all, none or a count of hero strings");
  return static_cast<int>(n);
}

bool binary_for(const std::string& out) {
  const std::filesystem::path p(out);
  const std::string ext = p.extension().string();
  if (ext == ".glb") return true;
  if (ext == ".gltf") return false;
  if (ext.empty()) throw SceneError("--out: " + out + ": no extension (expected .glb or .gltf)");
  throw SceneError("--out: " + out + ": unknown extension '" + ext + "' (expected .glb or .gltf)");
}

// What the file will hold, roughly (the animation keys dominate): refused when absurd.
void check_size(const ExportOptions& o, const SceneSpec& spec, long frames, int strings) {
  const double canopy = std::ceil(static_cast<double>(frames) / o.canopy_every) + 1.0;
  const double balloons = o.max_balloons ? std::min<double>(*o.max_balloons, spec.balloons.count) : spec.balloons.count;
  const double kept = strings < 0 ? balloons : std::min<double>(strings, balloons);
  const double points = o.string_points;
  const double bytes = canopy * (balloons * 28.0 + kept * points * 12.0) +
                       frames * (spec.curtains.count * spec.curtains.rows * spec.curtains.cols * 12.0 +
                                 spec.birds.count * 36.0);
  if (bytes > kMaxExportBytes)
    throw SceneError("export of scene " + spec.name + " (" + std::to_string(frames) + " frames, " +
                     std::to_string(static_cast<long>(balloons)) + " balloons, " +
                     std::to_string(static_cast<long>(kept)) + " strings) would be about " +
                     bytes_text(bytes) + ", more than the " + bytes_text(kMaxExportBytes) +
                     " an export may be; use fewer --frames or --fps, --max-balloons, --strings or --canopy-every");
}

// --add TIME:COUNT: COUNT balloons added at the chimney TIME seconds into the flight.
std::pair<double, int> addition(const std::string& text, double seconds) {
  const size_t colon = text.find(':');
  double t = -1.0;
  long n = -1;
  try {
    size_t a = 0, b = 0;
    if (colon != std::string::npos) {
      t = std::stod(text.substr(0, colon), &a);
      n = std::stol(text.substr(colon + 1), &b);
      if (a != colon || b != text.size() - colon - 1) t = -1.0;
    }
  } catch (const std::exception&) {
    t = -1.0;
  }
  if (!(t >= 0.0 && t <= seconds) || n < 1 || n > 100000)
    throw SceneError("--add: '" + text + "' is not TIME:COUNT with TIME in [0, " + scene_keys::format_double(seconds) +
                     "] s of the export and COUNT in [1, 100000]");
  return {t, static_cast<int>(n)};
}

// Progress on a terminal only: a pipe or a file gets nothing.
std::function<void(long, long)> progress_line() {
  if (::isatty(STDERR_FILENO) == 0) return {};
  return [last = -1L](long done, long total) mutable {
    const long percent = 100 * done / total;
    if (percent == last && done != total) return;
    last = percent;
    std::cerr << "\rlahaut export: frame " << done << " of " << total << " (" << percent << "%)"
              << (done == total ? "\n" : "") << std::flush;
  };
}

int run_export(const ExportOptions& o, const CLI::App& cmd) {
  const bool binary = binary_for(o.out);
  if (!o.motor.empty() && o.motor.size() != 3) throw SceneError("--motor: expected X,Y,Z, three numbers");
  const int strings = strings_kept(o.strings);
  const std::unique_ptr<Simulation> started = start_simulation(o.scene, o.load_state, cmd);
  Simulation& sim = *started;
  const SceneSpec spec = sim.spec();
  const long frames = o.frames ? *o.frames : std::lround(o.seconds * o.fps) + 1;
  step_count(static_cast<double>(frames - 1) / o.fps, spec);  // refuses a run of absurdly many steps
  check_size(o, spec, frames, strings);
  PendingStream file(o.out);  // fails now on an unwritable path, before the run

  const SceneMeshes chosen(o.scene.house_mesh, o.scene.balloon_mesh, o.bird_meshes, spec,
                           o.load_state.empty() ? o.scene.scene : o.load_state);
  exporter::ExportMeshes meshes;
  try {
    meshes = exporter::load_export_meshes(
        {chosen.house.path, chosen.balloon.path, chosen.bird_up.path, chosen.bird_down.path},
        glm::vec3(spec.house.size));
  } catch (const assets::AssetError& e) {
    throw assets::AssetError(chosen.explain(e.what()));
  }

  const auto t0 = std::chrono::steady_clock::now();
  exporter::RecordOptions ro;
  ro.frames = frames;
  ro.fps = o.fps;
  ro.strings = strings;
  ro.max_balloons = o.max_balloons.value_or(-1);
  ro.canopy_every = o.canopy_every;
  ro.string_points = o.string_points;
  ro.scripted = o.script;
  for (const std::string& a : o.add) ro.additions.push_back(addition(a, static_cast<double>(frames - 1) / o.fps));
  if (!o.motor.empty()) ro.thrust = Vec3{o.motor[0], o.motor[1], o.motor[2]};
  else if (o.boost) ro.thrust = Vec3{0.0, 0.0, spec.thrust.max > 0.0 ? spec.thrust.max : 1.0};
  ro.progress = progress_line();
  const exporter::Flight flight = exporter::record_flight(sim, ro);
  if (flight.diverged) {
    std::cerr << "lahaut export: the simulation diverged at t = " << flight.diverged_at << " s (stepping to frame "
              << flight.times.size() + 1 << " of " << frames << "): " << flight.divergence << "; no file written\n";
    return kDiverged;
  }
  exporter::WriteOptions wo;
  wo.scale = o.scale;
  wo.binary = binary;
  wo.version = LAHAUT_VERSION;
  wo.fps = o.fps;
  exporter::GltfStats st;
  const std::vector<unsigned char> bytes = exporter::write_gltf(flight, meshes, wo, &st);
  file.out().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  file.commit();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (o.json) {
    nlohmann::json j;
    j["out"] = o.out;
    j["scene"] = spec.name;
    j["backend"] = sim.backend_name();
    j["seed"] = std::to_string(spec.seed);
    j["frames"] = st.frames;
    j["canopy_frames"] = st.canopy_frames;
    j["fps"] = o.fps;
    j["seconds"] = static_cast<double>(st.frames - 1) / o.fps;
    j["scale"] = o.scale;
    j["balloons"] = st.balloons;
    j["strings"] = st.strings;
    j["curtains"] = st.curtains;
    j["birds"] = st.birds;
    j["nodes"] = st.nodes;
    j["bytes"] = bytes.size();
    j["wall_seconds"] = wall;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(1) << "lahaut export: wrote " << o.out << " (" << st.frames
              << " frames at " << o.fps << " fps, scene " << spec.name << " on " << sim.backend_name() << ": "
              << st.balloons << " balloons, " << st.strings << " strings, " << st.curtains << " curtains, "
              << st.birds << " birds; " << static_cast<double>(bytes.size()) / (1024.0 * 1024.0) << " MiB in "
              << wall << " s)\n";
  }
  return kOk;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "fly a scene and bake the flight into a glTF 2.0 file (.glb or .gltf)");
  add_scene_options(*cmd, o->scene, "up");
  cmd->add_option("--out", o->out, "FILE.glb (binary) or FILE.gltf (JSON, everything embedded)")->required();
  auto* seconds = cmd->add_option("--seconds", o->seconds, "simulated seconds: frames at 0, 1/fps, ... up to T")
                      ->check(in_range(1e-3, 1e6))
                      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "frames to export instead of --seconds (frame k at k / fps)")
      ->check(in_range(1, 10000000))
      ->excludes(seconds);
  cmd->add_option("--fps", o->fps, "frames per simulated second")->check(in_range(0.01, 1000.0))->capture_default_str();
  cmd->add_option("--scale", o->scale, "metres per scene unit (glTF's unit is the metre)")
      ->check(in_range(1e-6, 1e6))
      ->capture_default_str();
  cmd->add_flag("--script", o->script,
                "fly compare's scripted flight over the export: lift-off, boost along +x from T/3, a third of "
                "the balloons released at 2T/3 (they fly away)");
  cmd->add_option("--add", o->add,
                  "TIME:COUNT: add COUNT balloons at the chimney TIME seconds in (repeatable; up to the scene's "
                  "balloons.capacity); they appear in the file from then on");
  cmd->add_flag("--boost", o->boost, "fire the motor the whole run (thrust.max forward)");
  cmd->add_option("--motor", o->motor, "hold this thrust X,Y,Z the whole run (capped by thrust.max)")
      ->delimiter(',')
      ->expected(3)
      ->check(in_range(-1e6, 1e6));
  cmd->add_option("--bird-meshes", o->bird_meshes, "export this pair as the bird: UP,DOWN wing poses, same vertex order")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--strings", o->strings, "strings to export: all, none, or N (the N nearest the camera)")
      ->capture_default_str();
  cmd->add_option("--string-points", o->string_points,
                  "points per exported string (tube rings, each a joint), resampled along the simulated string")
      ->check(in_range(2, 64))
      ->capture_default_str();
  cmd->add_option("--max-balloons", o->max_balloons, "export only the N balloons nearest the camera at the start")
      ->check(in_range(0, 100000000));
  cmd->add_option("--canopy-every", o->canopy_every,
                  "key the balloons and strings on every K-th frame only (linear in between; the house, "
                  "curtains and birds keep every frame)")
      ->check(in_range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--load-state", o->load_state,
                  "start the flight from a state written by `lahaut step --save-state` (its scene and backend)");
  cmd->add_flag("--json", o->json, "print a JSON object: frames, balloons, strings, bytes, wall_seconds, ...");
  cmd->callback([o, cmd, &exit_code] {
    try {
      exit_code = run_export(*o, *cmd);
    } catch (const assets::AssetError& e) {  // a mesh or texture the scene or the command line names
      std::cerr << "lahaut export: " << e.what() << "\n";
      exit_code = kBadInput;
    }
  });
}

}  // namespace lahaut::cli
