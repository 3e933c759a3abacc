#include "commands/start_simulation.hpp"


#include "physics/scene_error.hpp"
#include "physics/state_io.hpp"
#include "sim/state_file.hpp"

namespace lahaut::cli {

std::unique_ptr<Simulation> start_simulation(const SceneOptions& scene, const std::string& load_state,
                                             const CLI::App& cmd) {
  if (load_state.empty()) {
    SceneSpec spec = load_scene(scene);
    limit_memory(scene);  // after the up-front refusal: a later allocation fails with one line
    return std::make_unique<Simulation>(std::move(spec), scene.backend);
  }
  for (const char* opt :
       {"--scene", "--backend", "--balloons", "--birds", "--seed", "--dt", "--house-mesh", "--balloon-mesh"})
    if (cmd.count(opt) > 0)
      throw SceneError(std::string("--load-state: the state carries its own scene and backend; ") + opt +
                       " cannot change them");
  const std::vector<uint8_t> bytes = read_state_file(load_state);
  auto sim = std::make_unique<Simulation>(SceneSpec{}, backend_names().front());  // replaced by the state's
  try {
    sim->restore_state(bytes);
  } catch (const StateError& e) {
    throw SceneError(load_state + ": " + e.what());
  }
  return sim;
}

}  // namespace lahaut::cli
