// The options every scene-running subcommand shares (--scene, --backend, --balloons, --birds,
// --seed, --dt, --house-mesh, --balloon-mesh) and how they turn into a validated SceneSpec.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "physics/backend.hpp"
#include "physics/scene_spec.hpp"

namespace lahaut::cli {

struct SceneOptions {
  std::string scene;
  // --max-memory: the most a run may hold, in bytes ("4G", "512M", "1.5GiB", "2000000000");
  // unset: kDefaultMemoryShare of the machine's physical memory.
  std::optional<double> max_memory;
  // The backend(s) the memory estimate is for: unset, --backend; "" both at once (compare).
  std::optional<std::string> estimate_for;
  std::string backend = backend_names().front();  // the registry's first: custom
  std::optional<int> balloons;
  std::optional<int> birds;
  std::optional<uint64_t> seed;
  std::optional<double> dt;
  // --house-mesh, --balloon-mesh: override the scene's [meshes] house and balloon. The house's
  // shape is the physics' too (house_mesh_fit.hpp), so every scene-running command has them.
  std::string house_mesh, balloon_mesh;
};

// A CLI11 check that the value converts to T and lies in [lo, hi]. Unlike CLI::Range it refuses
// NaN and infinities, and its message reads "--dt: 2 is out of range: expected a number in
// [1e-06, 1]" (CLI11 puts the option's name first).
CLI::Validator in_range(int lo, int hi);
CLI::Validator in_range(double lo, double hi);

void add_scene_options(CLI::App& cmd, SceneOptions& options, const std::string& default_scene);
// Throws SceneError (one line naming the scene or file, the key and the reason), and refuses a
// scene whose memory estimate (estimate_scene_bytes) is above the cap (memory_cap).
SceneSpec load_scene(const SceneOptions& options);

// The default --max-memory: this share of the machine's physical memory, leaving the rest to
// the system and other programs, so that a run too large fails with a message, not the kernel's
// out-of-memory kill of this or another process.
inline constexpr double kDefaultMemoryShare = 0.5;
double memory_cap(const SceneOptions& options);
// For headless runs: caps the address space (RLIMIT_AS) at what the process holds now plus the
// cap, so that an allocation beyond it fails (std::bad_alloc, made one line and exit 2 by main)
// instead of the kernel killing the process. Not under AddressSanitizer, which reserves
// terabytes of address space up front.
void limit_memory(const SceneOptions& options);
// What the last load_scene ran, for main's out-of-memory line: "scene up with 20000 balloons
// (estimated at 3.1 GiB) under the --max-memory cap of 12 GiB"; empty before any.
const std::string& memory_context();

// The fixed steps that cover `seconds` at the scene's dt. Throws SceneError when they are more
// than kMaxSteps (a dt of 1e-9 with --seconds 10 would step for days).
inline constexpr double kMaxSteps = 1e9;
long step_count(double seconds, const SceneSpec& spec);

}  // namespace lahaut::cli
