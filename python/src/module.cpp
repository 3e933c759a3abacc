// The `lahaut` Python module: scenes, simulations, their state as numpy views, and the errors.
// docs/python.md is the guide; lahaut.pyi beside the built module gives editors the types.
#include "bindings.hpp"

PYBIND11_MODULE(lahaut, m) {
  m.doc() = R"(Lahaut from Python: scenes, simulations on either backend, state as numpy arrays.

    import lahaut
    scene = lahaut.Scene("seed")
    scene["balloons.count"] = 10
    sim = lahaut.Simulation(scene, backend="bullet", seed=1)
    sim.step(600)
    print(sim.house.position, sim.summary()["house_altitude"], sim.state_hash)

See docs/python.md.)";
  using namespace lahaut::python;
  register_errors(m);
  register_scene(m);
  register_views(m);
  register_simulation(m);
}
