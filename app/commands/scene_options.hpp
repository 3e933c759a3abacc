// The options every scene-running subcommand shares (--scene, --backend, --balloons, --birds,
// --seed, --dt) and how they turn into a validated SceneSpec.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "physics/scene_spec.hpp"

namespace lahaut::cli {

struct SceneOptions {
  std::string scene;
  std::string backend = "custom";
  std::optional<int> balloons;
  std::optional<int> birds;
  std::optional<uint64_t> seed;
  std::optional<double> dt;
};

void add_scene_options(CLI::App& cmd, SceneOptions& options, const std::string& default_scene);
// Throws SceneError (one line naming the scene or file, the key and the reason).
SceneSpec load_scene(const SceneOptions& options);

}  // namespace lahaut::cli
