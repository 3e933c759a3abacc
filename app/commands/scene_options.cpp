#include "commands/scene_options.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <type_traits>

#include "physics/backend.hpp"
#include "physics/scene_error.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"

namespace lahaut::cli {

namespace {

std::string number_text(double v) { return scene_keys::format_double(v); }
std::string number_text(int v) { return std::to_string(v); }

template <class T>
CLI::Validator range_check(T lo, T hi, const char* what) {
  const std::string range = "[" + number_text(lo) + ", " + number_text(hi) + "]";
  return CLI::Validator(
      [lo, hi, range, what](std::string& input) -> std::string {
        T v{};
        const bool converted = CLI::detail::lexical_cast(input, v);
        if (!converted) return "'" + input + "' is not " + what + " (expected " + what + " in " + range + ")";
        if constexpr (std::is_floating_point_v<T>)
          if (!std::isfinite(v)) return input + " is not finite (expected " + what + " in " + range + ")";
        if (v < lo || v > hi) return input + " is out of range (expected " + what + " in " + range + ")";
        return {};
      },
      range);
}

// Seeds are 64-bit: digits only (CLI11 would wrap "-1" to 2^64 - 1 and saturate 2^64).
CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        uint64_t v = 0;
        const auto [end, ec] = std::from_chars(input.data(), input.data() + input.size(), v);
        if (input.empty() || ec != std::errc() || end != input.data() + input.size())
          return "'" + input + "' is not a seed (expected an integer in [0, 18446744073709551615])";
        return {};
      },
      "[0, 2^64 - 1]");
}

}  // namespace

CLI::Validator in_range(int lo, int hi) { return range_check(lo, hi, "an integer"); }
CLI::Validator in_range(double lo, double hi) { return range_check(lo, hi, "a number"); }

void add_scene_options(CLI::App& cmd, SceneOptions& o, const std::string& default_scene) {
  o.scene = default_scene;
  cmd.add_option("--scene", o.scene, "a named scene (seed, balloon, curtain, ...) or a .toml file")
      ->capture_default_str();
  cmd.add_option("--backend", o.backend, "physics backend")
      ->check(CLI::IsMember(backend_names()))
      ->capture_default_str();
  cmd.add_option("--balloons", o.balloons, "balloons attached at the start (overrides the scene)")
      ->check(in_range(0, 100000000));
  cmd.add_option("--birds", o.birds, "birds in the flock around the house (overrides the scene's birds.count; 0: none)")
      ->check(in_range(0, 100000));
  cmd.add_option("--seed", o.seed, "random seed (overrides the scene)")->check(seed_check());
  cmd.add_option("--dt", o.dt, "fixed timestep in seconds (overrides the scene)")->check(in_range(1e-6, 1.0));
}

SceneSpec load_scene(const SceneOptions& o) {
  SceneSpec spec = resolve_scene(o.scene);
  if (o.balloons) {
    if (spec.balloons.capacity > 0 && spec.balloons.capacity < *o.balloons) spec.balloons.capacity = 0;
    spec.balloons.count = *o.balloons;
  }
  if (o.birds) spec.birds.count = *o.birds;
  if (o.seed) spec.seed = *o.seed;
  if (o.dt) spec.dt = *o.dt;
  // The options are range-checked already; what is left is how they combine with the scene
  // (a count too large for memory), so the message names the options given.
  std::string given;
  if (o.balloons) given += " --balloons " + std::to_string(*o.balloons);
  if (o.birds) given += " --birds " + std::to_string(*o.birds);
  if (o.dt) given += " --dt " + number_text(*o.dt);
  if (!given.empty()) validate_scene(spec, "scene " + spec.name + " with" + given);
  return spec;
}

long step_count(double seconds, const SceneSpec& spec) {
  const double steps = seconds / spec.dt;
  if (!(steps <= kMaxSteps))
    throw SceneError("--seconds " + number_text(seconds) + " at the scene's dt of " + number_text(spec.dt) +
                     " s is " + number_text(std::round(steps)) + " steps, more than the " + number_text(kMaxSteps) +
                     " a run may take");
  return std::lround(steps);
}

}  // namespace lahaut::cli
