// lahaut.Simulation: a Simulation (app/sim) stepped from Python. Steps run without the GIL;
// controls, live keys, the summary of `lahaut step --json` (RunSummary), the state hash and
// the saved state are the core's own, so Python and the CLI agree bit for bit.
#include <chrono>
#include <climits>

#include "arguments.hpp"
#include "bindings.hpp"
#include "physics/backend.hpp"
#include "physics/scene_key_set.hpp"
#include "sim/run_summary.hpp"
#include "sim/scene_files.hpp"
#include "sim/state_file.hpp"

namespace lahaut::python {
namespace {

// With the GIL released, steps are taken in chunks this long (wall time) between checks for
// Ctrl-C, so a long step(n) can be interrupted.
constexpr double kSignalCheckSeconds = 0.1;

std::string joined_backends() {
  std::string s;
  for (const std::string& n : backend_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string diverged_message(const Simulation& sim) {
  return "the simulation diverged: " + sim.stats().divergence;  // as `lahaut step` says it
}

// Clears the busy flag however the step ends.
struct Busy {
  std::atomic<bool>& flag;
  ~Busy() { flag = false; }
};

std::unique_ptr<PySimulation> make(const PyScene& scene, py::handle backend, py::handle seed, py::handle birds) {
  if (!PyUnicode_Check(backend.ptr()))
    raise(PyExc_TypeError, "Simulation: backend must be a str (" + joined_backends() + "), got " + type_name(backend));
  const std::string name = backend.cast<std::string>();
  const std::vector<std::string> names = backend_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    raise(PyExc_ValueError, "Simulation: unknown backend '" + name + "' (expected one of " + joined_backends() + ")");
  SceneSpec spec = scene.spec;
  const std::string where = "scene " + spec.name;
  if (!seed.is_none()) set_key_value(spec, "seed", seed, where);
  if (!birds.is_none()) set_key_value(spec, "birds.count", birds, where);
  // The files that shape its physics (canopy.shape, the house mesh), read as the CLI reads them;
  // a notice is a UserWarning, a file that does not load a SceneError.
  for (const std::string& n : read_scene_files(spec))
    if (PyErr_WarnEx(PyExc_UserWarning, (where + ": " + n).c_str(), 1) != 0) throw py::error_already_set();
  auto s = std::make_unique<PySimulation>();
  s->sim = std::make_unique<Simulation>(std::move(spec), name);
  return s;
}

void step(PySimulation& s, py::handle n_obj) {
  const long long n = integer_arg(n_obj, "step: n", 0, LLONG_MAX);
  s.check_live("step");
  s.release_views();
  s.stepping = true;
  Busy busy{s.stepping};
  long long done = 0;
  while (done < n && !s.sim->diverged()) {
    {
      py::gil_scoped_release nogil;
      const auto t0 = std::chrono::steady_clock::now();
      do {
        s.sim->step();
        ++done;
      } while (done < n && !s.sim->diverged() &&
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < kSignalCheckSeconds);
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  if (s.sim->diverged()) raise(diverged_error_type(), diverged_message(*s.sim));
}

void set_live(PySimulation& s, const std::string& key, py::handle value) {
  s.check_live("set");
  const std::string where = "scene " + s.sim->spec().name;
  const scene_keys::Key& k = find_scene_key(key, where);
  if (!k.live)
    raise(scene_error_type(), where + ": '" + key +
                                  "' is not a live key (it acts at the next build: set it on a Scene and "
                                  "make a new Simulation)");
  SceneSpec spec = s.sim->spec();
  set_key_value(spec, key, value, where);
  s.release_views();  // a new bird count re-spawns the flock
  s.sim->apply_live_params(spec);
}

std::vector<uint8_t> bytes_arg(py::handle data, const std::string& what) {
  if (!PyBytes_Check(data.ptr()) && !PyByteArray_Check(data.ptr()) && !PyMemoryView_Check(data.ptr()))
    raise(PyExc_TypeError, what + " must be bytes (from save_state), got " + type_name(data));
  const std::string b = py::bytes(py::reinterpret_borrow<py::object>(data)).cast<std::string>();
  return {b.begin(), b.end()};
}

void load_state(PySimulation& s, py::handle data) {
  s.check_idle("load_state");
  const std::vector<uint8_t> bytes = bytes_arg(data, "load_state: data");
  s.release_views();
  s.sim->restore_state(bytes);  // StateError: lahaut.StateError, the simulation as it was
}

// The hot swap: lahaut.DivergedError (the core's one line) for a diverged world, ValueError for a
// name that is no backend; either way the simulation is as it was.
void switch_backend(PySimulation& s, py::handle backend) {
  if (!PyUnicode_Check(backend.ptr()))
    raise(PyExc_TypeError, "switch_backend: backend must be a str (" + joined_backends() + "), got " + type_name(backend));
  const std::string name = backend.cast<std::string>();
  const std::vector<std::string> names = backend_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    raise(PyExc_ValueError, "switch_backend: unknown backend '" + name + "' (expected one of " + joined_backends() + ")");
  s.check_idle("switch_backend");
  s.release_views();
  try {
    s.sim->switch_backend(name);
  } catch (const SwapError& e) {
    raise(diverged_error_type(), e.what());
  }
}

py::bytes save_state(const PySimulation& s) {
  s.check_idle("save_state");
  const std::vector<uint8_t> b = s.sim->save_state();
  return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
}

py::object summary(const PySimulation& s) {
  s.check_idle("summary");
  static const py::handle loads = py::object(py::module_::import("json").attr("loads")).release();  // leaked, as in arguments.cpp
  return loads(RunSummary().to_json(*s.sim).dump());
}

py::tuple tuple3(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

}  // namespace

void PySimulation::release_views() {
  if (held.use_count() > 1) {
    sim->hand_over_snapshots(held->world, held->anim);
    held = std::make_shared<HeldSnapshots>();
  }
  held->house_copied = false;  // the next read copies the house of the new state
}

void PySimulation::check_live(const char* what) const {
  check_idle(what);
  if (sim->diverged()) raise(diverged_error_type(), diverged_message(*sim));
}

void register_simulation(py::module_& m) {
  m.def("backend_names", &backend_names, "The backends a Simulation takes (\"custom\", \"bullet\").");
  m.def(
      "render",
      [](py::object sim, py::handle width, py::handle height, py::handle camera) -> py::object {
        if (!py::isinstance<PySimulation>(sim))
          raise(PyExc_TypeError, "render: sim must be a lahaut.Simulation, got " + type_name(sim));
        if (!PyUnicode_Check(camera.ptr())) raise(PyExc_TypeError, "render: camera must be a str, got " + type_name(camera));
        py::object drawing;
        try {
          drawing = py::module_::import("_lahaut_render");  // links GL: apart, imported on first use
        } catch (const py::error_already_set& e) {
          if (!e.matches(PyExc_ImportError)) throw;
          raise(error_type(), "render: this build has no renderer (_lahaut_render: built with LAHAUT_GUI=ON)");
        }
        return drawing.attr("render")(sim, width, height, camera);
      },
      py::arg("sim"), py::arg("width") = 640, py::arg("height") = 360, py::arg("camera") = "default",
      "The simulation's current state drawn as `lahaut render` draws it: an (height, width, 3) uint8 "
      "array. Needs an OpenGL 3.3 context (a display; under xvfb-run without one): lahaut.Error, "
      "one line, where none can be made. camera: a preset of `lahaut render --camera`.");
  m.def(
      "read_state_file",
      [](py::handle path) {
        const std::vector<uint8_t> b = read_state_file(path_arg(path, "read_state_file: path"));
        return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
      },
      py::arg("path"), "The state in a file `lahaut step --save-state` wrote, as load_state() takes it.");
  m.def(
      "write_state_file",
      [](py::handle path, py::handle data) {
        write_state_file(path_arg(path, "write_state_file: path"), bytes_arg(data, "write_state_file: data"));
      },
      py::arg("path"), py::arg("data"), "Writes save_state() bytes as `lahaut step --load-state` reads them.");

  py::class_<PySimulation>(m, "Simulation", R"(One scene on one backend, stepped at the scene's fixed dt.

The state reads as numpy arrays without copying (sim.house, .balloons, .strings, .curtains,
.birds): read-only float32 views of the current step. A view stays safe to read for as long as
you hold it, but only shows the state it was read at: after step(), load_state() or set(),
read it again (docs/python.md, "View lifetime").)")
      .def(py::init(&make), py::arg("scene"), py::arg("backend") = backend_names().front(),
           py::arg("seed") = py::none(), py::arg("birds") = py::none(),
           "Builds `scene` (copied) on `backend` (backend_names()); seed and birds override the "
           "scene's seed and birds.count, checked as scene keys.")
      .def_static(
          "from_state",
          [](py::handle data) {
            auto s = std::make_unique<PySimulation>();
            s->sim = std::make_unique<Simulation>(SceneSpec{}, backend_names().front());  // replaced by the state's
            s->sim->restore_state(bytes_arg(data, "Simulation.from_state: data"));
            return s;
          },
          py::arg("data"), "A new Simulation continuing a save_state(): its scene, backend and steps.")
      .def("step", &step, py::arg("n") = 1,
           "Takes n fixed steps (the GIL released meanwhile). Raises lahaut.DivergedError when the "
           "simulation diverges (having stopped at that step), and at every step() after.")
      .def_property_readonly("time", [](const PySimulation& s) { return s.sim->time(); }, "Simulated seconds.")
      .def_property_readonly("dt", [](const PySimulation& s) { return s.sim->spec().dt; }, "The fixed step, seconds.")
      .def_property_readonly("steps", [](const PySimulation& s) { return s.sim->steps(); }, "Steps taken.")
      .def_property_readonly("backend", [](const PySimulation& s) { return s.sim->backend_name(); },
                             "The backend it runs on (a state loaded from another switches it).")
      .def_property_readonly("scene", [](const PySimulation& s) { return PyScene{s.sim->spec()}; },
                             "A copy of the running scene (live keys as set()).")
      .def_property_readonly("diverged", [](const PySimulation& s) { return s.sim->diverged(); },
                             "Whether a step diverged (steps and controls then raise DivergedError).")
      .def_property_readonly("divergence", [](const PySimulation& s) { return s.sim->stats().divergence; },
                             "Which part diverged and why; \"\" while it has not.")
      .def_property_readonly("house", [](py::object self) { return state_object(self, "house"); },
                             "The house: position, velocity, orientation, size, thrust.")
      .def_property_readonly("balloons", [](py::object self) { return state_object(self, "balloons"); },
                             "Every balloon: positions, orientations, velocities, radii, colors, attached.")
      .def_property_readonly("strings", [](py::object self) { return state_object(self, "strings"); },
                             "The strings: points (N, P, 3), or packed and offsets; strings[i].")
      .def_property_readonly("birds", [](py::object self) { return state_object(self, "birds"); },
                             "The flock: positions, velocities, orientations, flaps.")
      .def_property_readonly("curtains", [](py::object self) { return state_object(self, "curtains"); },
                             "A list of (rows, cols, 3) views, one per curtain, row 0 on the rod.")
      .def(
          "add_balloons",
          [](PySimulation& s, py::handle k) {
            const long long n = integer_arg(k, "add_balloons: k", 0, 100000000);
            s.check_live("add_balloons");
            if (s.sim->controls().add_balloons > INT_MAX - n)
              raise(PyExc_ValueError, "add_balloons: too many balloons queued");
            s.sim->add_balloons(static_cast<int>(n));
          },
          py::arg("k"), "Queues k balloons to be added at the chimney on the next step.")
      .def(
          "release_balloons",
          [](PySimulation& s, py::handle k) {
            const long long n = integer_arg(k, "release_balloons: k", 0, 100000000);
            s.check_live("release_balloons");
            if (s.sim->controls().release_balloons > INT_MAX - n)
              raise(PyExc_ValueError, "release_balloons: too many balloons queued");
            s.sim->release_balloons(static_cast<int>(n));
          },
          py::arg("k"), "Queues k of the attached balloons (the latest first) to be let go on the next step.")
      .def_property(
          "motor", [](const PySimulation& s) { return tuple3(s.sim->controls().thrust); },
          [](PySimulation& s, py::handle v) {
            const glm::dvec3 t = vec3_arg(v, "motor");
            s.check_live("motor");
            s.sim->set_thrust({t.x, t.y, t.z});
          },
          "The thrust (x, y, z) held from the next step on, capped at the scene's thrust.max (reads "
          "back capped).")
      .def("set", &set_live, py::arg("key"), py::arg("value"),
           "Sets a live key (e.g. \"wind.velocity\", \"curtains.stiffness\") on the running "
           "simulation, with the scene file's checks; lahaut.SceneError for a key that is not live.")
      .def("summary", &summary, "The dict `lahaut step --json` prints for this run so far.")
      .def_property_readonly("state_hash", [](const PySimulation& s) { return hex64(s.sim->state_hash()); },
                             "The state hash `lahaut step` reports (16 hex digits).")
      .def("save_state", &save_state, "The whole state as bytes (load_state / from_state continue it bit for bit).")
      .def("load_state", &load_state, py::arg("data"),
           "Continues from save_state() bytes (their scene and backend); lahaut.StateError on bytes it "
           "cannot take, leaving the simulation as it was.")
      .def("switch_backend", &switch_backend, py::arg("backend"),
           "Carries the running flight over to `backend` (backend_names()) where it is: the house, "
           "balloons (attached or free), strings, curtains, time, steps, controls and flock go on; "
           "positions move by less than 1% of a balloon radius. lahaut.DivergedError once the "
           "simulation diverged (nothing changes), ValueError for an unknown backend.")
      .def("__repr__", [](const PySimulation& s) {
        return "<lahaut.Simulation '" + s.sim->spec().name + "' on " + s.sim->backend_name() + ", " +
               std::to_string(s.sim->steps()) + " steps>";
      });
}

}  // namespace lahaut::python
