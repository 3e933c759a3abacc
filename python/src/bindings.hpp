// What the binding's files share: the Python-side Scene and Simulation objects, the exceptions
// and the registration of each part into the module (module.cpp calls them in order).
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <string>
#include <string_view>

#include "anim/anim_snapshot.hpp"
#include "physics/scene_spec.hpp"
#include "physics/snapshot.hpp"
#include "sim/simulation.hpp"

namespace lahaut::python {

namespace py = pybind11;

// lahaut.Scene: a SceneSpec the user edits key by key before a Simulation is made of it.
struct PyScene {
  SceneSpec spec;
};

// Snapshots a Simulation handed over (Simulation::hand_over_snapshots) while numpy views into
// them were alive: the views' memory now lives here until the last of them is gone.
struct HeldSnapshots {
  WorldSnapshot world;
  AnimSnapshot anim;
  // The house's vectors live inside the snapshot object, not in a buffer a move keeps, so its
  // views read them from here: copied from the simulation once per step, on the first read.
  bool house_copied = false;
  glm::vec3 house[4]{};  // position, velocity, size, thrust
};

// lahaut.Simulation. `held` is shared by every view of the current state (through each
// array's base); before anything that may reallocate the simulation's snapshots (a step, a
// restore, a live key), the snapshots are handed into it if a view is alive, so no view ever
// points at freed memory: it keeps showing the state it was read at.
struct PySimulation {
  std::unique_ptr<Simulation> sim;
  std::shared_ptr<HeldSnapshots> held = std::make_shared<HeldSnapshots>();
  std::atomic<bool> stepping{false};  // a step runs without the GIL: other calls must wait it out

  void release_views();
  void check_idle(const char* what) const;    // lahaut.Error while another thread steps it (below)
  void check_live(const char* what) const;    // check_idle, and DivergedError once diverged
};

// The exception types (errors.cpp). SceneError and StateError are ValueErrors too,
// DivergedError a RuntimeError.
[[noreturn]] void raise(PyObject* type, const std::string& message);
PyObject* error_type();
PyObject* scene_error_type();
PyObject* state_error_type();
PyObject* diverged_error_type();

inline void PySimulation::check_idle(const char* what) const {
  if (stepping) raise(error_type(), std::string(what) + ": the simulation is stepping in another thread");
}

void register_errors(py::module_& m);
// For a second extension module (_lahaut_render): the exception types of the imported lahaut.
void adopt_errors(const py::module_& lahaut);
void register_scene(py::module_& m);
void register_views(py::module_& m);
void register_simulation(py::module_& m);
// sim.house, .balloons, .strings, .birds (objects whose properties are numpy views) and
// .curtains (a list of views), for the Simulation object `sim` (state_views.cpp).
py::object state_object(py::object sim, std::string_view which);

}  // namespace lahaut::python
