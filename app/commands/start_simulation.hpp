// The simulation a headless run starts from: the scene of the scene options built new, or the
// state of --load-state FILE (written by `lahaut step --save-state`), which carries its own scene,
// live parameters and backend. `lahaut step` and `lahaut export` start from here.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "commands/scene_options.hpp"
#include "sim/simulation.hpp"

namespace lahaut::cli {

// load_state empty: load_scene(scene) and limit_memory. Else the saved state; a scene option also
// given on `cmd` is refused. Throws SceneError with one line naming the file or option.
std::unique_ptr<Simulation> start_simulation(const SceneOptions& scene, const std::string& load_state,
                                             const CLI::App& cmd);

}  // namespace lahaut::cli
