#include "commands/scene_options.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <iostream>
#include <string>
#include <type_traits>

#include "commands/scene_meshes.hpp"
#include "physics/backend.hpp"
#include "physics/scene_error.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"
#include "sim/scene_files.hpp"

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

// "4G", "512M", "1.5GiB", "64k", "2000000000" (bytes): a positive size, 1024-based units.
bool parse_bytes(const std::string& text, double& out) {
  size_t end = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &end);
  } catch (const std::exception&) {
    return false;
  }
  std::string unit = text.substr(end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();
  const char* const kUnits = "KMGT";
  double scale = 1.0;
  if (unit == "B") unit.clear();
  if (unit.size() == 1) {
    const char* at = std::strchr(kUnits, unit[0]);
    if (at == nullptr || *at == '\0') return false;
    for (const char* u = kUnits; u <= at; ++u) scale *= 1024.0;
  } else if (!unit.empty()) {
    return false;
  }
  out = v * scale;
  return std::isfinite(out) && out > 0.0;
}

CLI::Validator bytes_check() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        double v = 0.0;
        if (!parse_bytes(input, v))
          return "'" + input + "' is not a memory size (expected a positive size such as 4G, 512M or 2000000000)";
        if (v < 1024.0 * 1024.0) return input + " is out of range (expected at least 1M)";
        return {};
      },
      "SIZE");
}

std::string g_memory_context;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kUnderAsan = true;
#else
constexpr bool kUnderAsan = false;
#endif
#else
constexpr bool kUnderAsan = false;
#endif

}  // namespace

double memory_cap(const SceneOptions& o) {
  if (o.max_memory) return *o.max_memory;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 8.0 * 1024 * 1024 * 1024;  // unknown: a modest 8 GiB
  return kDefaultMemoryShare * static_cast<double>(pages) * static_cast<double>(page);
}

const std::string& memory_context() { return g_memory_context; }

void limit_memory(const SceneOptions& o) {
  if (kUnderAsan) return;
  long pages = 0;  // the address space held now, in pages (/proc/self/statm's first field)
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  const double limit = static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGE_SIZE)) + memory_cap(o);
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) != 0) return;
  const rlim_t want = static_cast<rlim_t>(std::min(limit, 1e18));
  if (r.rlim_max != RLIM_INFINITY && want > r.rlim_max) return;  // a lower hard limit holds already
  if (r.rlim_cur != RLIM_INFINITY && want > r.rlim_cur) return;  // so does a lower soft one
  r.rlim_cur = want;
  setrlimit(RLIMIT_AS, &r);
}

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
  cmd.add_option("--house-mesh", o.house_mesh,
                 "this mesh is the house, drawn and flown: scaled to the house's size, its collider, "
                 "chimney and windows taken from it (docs/assets.md); overrides [meshes] house");
  cmd.add_option("--balloon-mesh", o.balloon_mesh,
                 "draw this mesh as the balloon, fitted to its two spheres; overrides [meshes] balloon");
  cmd.add_option_function<std::string>(
         "--max-memory",
         [&o](const std::string& text) {
           double v = 0.0;
           parse_bytes(text, v);  // checked already
           o.max_memory = v;
         },
         "the most memory the run may use (4G, 512M, ...); a scene estimated above it is refused "
         "(default: half of the machine's physical memory)")
      ->check(bytes_check());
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
  // The files that shape the physics (canopy.shape, the house mesh), read before the estimate
  // and the build. --house-mesh replaces the scene's house, fitted afresh (its hull too).
  const SceneMeshes meshes(o.house_mesh, o.balloon_mesh, {}, spec, o.scene);
  if (!o.house_mesh.empty()) spec.meshes.house = o.house_mesh, spec.house.hull.clear();
  if (!o.balloon_mesh.empty()) spec.meshes.balloon = o.balloon_mesh;
  for (const std::string& notice : read_scene_files(spec, meshes.house.named_by))
    std::cerr << "lahaut: notice: " << notice << "\n";
  // The options are range-checked already; what is left is how they combine with the scene
  // (a count too large for memory), so the message names the options given.
  std::string given;
  if (o.balloons) given += " --balloons " + std::to_string(*o.balloons);
  if (o.birds) given += " --birds " + std::to_string(*o.birds);
  if (o.dt) given += " --dt " + number_text(*o.dt);
  if (!given.empty()) validate_scene(spec, "scene " + spec.name + " with" + given);
  // Under the cap (--max-memory): the estimate counts what a step holds (bodies, strings, the
  // contact and pair lists, Bullet's world), calibrated on measured resident memory.
  const double need = estimate_scene_bytes(spec, o.estimate_for.value_or(o.backend)), cap = memory_cap(o);
  // A capacity the scene sets above its count is memory held too: say so.
  const bool room = spec.balloons.capacity > spec.balloons.count;
  const std::string what = "scene " + spec.name + " with " + std::to_string(spec.balloons.count) + " balloons" +
                           (room ? " (room for " + std::to_string(spec.balloons.capacity) + ")" : "");
  const std::string cap_text = "the --max-memory cap of " + bytes_text(cap) +
                               (o.max_memory ? "" : " (half of this machine's memory)");
  if (need > cap)
    throw SceneError(what + " needs about " + bytes_text(need) + ", more than " + cap_text);
  g_memory_context = what + " (estimated at " + bytes_text(need) + ") under " + cap_text;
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
