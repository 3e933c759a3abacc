// lahaut.Error and its kinds, and the translation of the core's exceptions into them: every
// message is the core's one line, the same the CLI prints after "lahaut: ".
#include <new>

#include "bindings.hpp"
#include "physics/scene_error.hpp"
#include "physics/state_io.hpp"

namespace lahaut::python {
namespace {

PyObject* g_error = nullptr;
PyObject* g_scene_error = nullptr;
PyObject* g_state_error = nullptr;
PyObject* g_diverged_error = nullptr;

PyObject* make_type(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string full = std::string("lahaut.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases, nullptr);
  if (!t) throw py::error_already_set();
  m.add_object(name, py::handle(t));  // the module holds a reference; ours lives as long
  return t;
}

}  // namespace

void raise(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

PyObject* error_type() { return g_error; }
PyObject* scene_error_type() { return g_scene_error; }
PyObject* state_error_type() { return g_state_error; }
PyObject* diverged_error_type() { return g_diverged_error; }

void adopt_errors(const py::module_& lahaut) {
  g_error = lahaut.attr("Error").ptr();  // the module keeps them alive
  g_scene_error = lahaut.attr("SceneError").ptr();
  g_state_error = lahaut.attr("StateError").ptr();
  g_diverged_error = lahaut.attr("DivergedError").ptr();
}

void register_errors(py::module_& m) {
  g_error = make_type(m, "Error", PyExc_Exception, "Base of every error lahaut raises.");
  py::tuple value_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError));
  g_scene_error = make_type(m, "SceneError", value_bases.ptr(),
                            "A scene that does not load or a key or value it refuses (also a "
                            "ValueError). The message names where and why, as the CLI's does.");
  g_state_error = make_type(m, "StateError", value_bases.ptr(),
                            "Bytes load_state cannot take (also a ValueError).");
  py::tuple runtime_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError));
  g_diverged_error = make_type(m, "DivergedError", runtime_bases.ptr(),
                               "The simulation diverged (also a RuntimeError); the message names "
                               "the part. Steps and controls raise it from then on; load_state "
                               "goes back to a saved state.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      PyErr_SetString(g_scene_error, e.what());
    } catch (const StateError& e) {
      PyErr_SetString(g_state_error, e.what());
    }
  });
}

}  // namespace lahaut::python
