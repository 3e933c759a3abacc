// The options every scene-running subcommand shares (--scene, --backend, --balloons, --birds,
// --seed, --dt) and how they turn into a validated SceneSpec.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "physics/backend.hpp"
#include "physics/scene_spec.hpp"

namespace lahaut::cli {

struct SceneOptions {
  std::string scene;
  std::string backend = backend_names().front();  // the registry's first: custom
  std::optional<int> balloons;
  std::optional<int> birds;
  std::optional<uint64_t> seed;
  std::optional<double> dt;
};

// A CLI11 check that the value converts to T and lies in [lo, hi]. Unlike CLI::Range it refuses
// NaN and infinities, and its message reads "--dt: 2 is out of range: expected a number in
// [1e-06, 1]" (CLI11 puts the option's name first).
CLI::Validator in_range(int lo, int hi);
CLI::Validator in_range(double lo, double hi);

void add_scene_options(CLI::App& cmd, SceneOptions& options, const std::string& default_scene);
// Throws SceneError (one line naming the scene or file, the key and the reason).
SceneSpec load_scene(const SceneOptions& options);

// The fixed steps that cover `seconds` at the scene's dt. Throws SceneError when they are more
// than kMaxSteps (a dt of 1e-9 with --seconds 10 would step for days).
inline constexpr double kMaxSteps = 1e9;
long step_count(double seconds, const SceneSpec& spec);

}  // namespace lahaut::cli
