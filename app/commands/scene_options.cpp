#include "commands/scene_options.hpp"

#include "physics/backend.hpp"
#include "physics/scene_toml.hpp"

namespace lahaut::cli {

void add_scene_options(CLI::App& cmd, SceneOptions& o, const std::string& default_scene) {
  o.scene = default_scene;
  cmd.add_option("--scene", o.scene, "a named scene (seed, balloon, curtain, ...) or a .toml file")
      ->capture_default_str();
  cmd.add_option("--backend", o.backend, "physics backend")
      ->check(CLI::IsMember(backend_names()))
      ->capture_default_str();
  cmd.add_option("--balloons", o.balloons, "balloons attached at the start (overrides the scene)")
      ->check(CLI::Range(0, 100000000));
  cmd.add_option("--birds", o.birds, "birds in the flock around the house (overrides the scene's birds.count; 0: none)")
      ->check(CLI::Range(0, 100000));
  cmd.add_option("--seed", o.seed, "random seed (overrides the scene)");
  cmd.add_option("--dt", o.dt, "fixed timestep in seconds (overrides the scene)")->check(CLI::Range(1e-6, 1.0));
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
  validate_scene(spec, "scene " + spec.name + " (with the command's options)");
  return spec;
}

}  // namespace lahaut::cli
