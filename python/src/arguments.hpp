// Checks of the arguments a user passes, each failing with one line that names the call and
// what it wanted (pybind11's own conversion errors list every overload over several lines, and
// would turn 3.7 into 3 or a bool into 1). Nothing is coerced silently.
#pragma once

#include <glm/vec3.hpp>

#include <string>

#include "bindings.hpp"
#include "physics/scene_keys.hpp"

namespace lahaut::python {

// An int (Python's or numpy's, not a bool) in [lo, hi], or TypeError / ValueError
// "WHAT must be an integer, got str" / "WHAT must be >= 0, got -1".
long long integer_arg(py::handle v, const std::string& what, long long lo, long long hi);
// Three finite numbers (a tuple, a list, a (3,) array), or ValueError.
glm::dvec3 vec3_arg(py::handle v, const std::string& what);
// A str or os.PathLike, as a str, or TypeError.
std::string path_arg(py::handle v, const std::string& what);
// "str", "numpy.ndarray": the type of v as a message names it.
std::string type_name(py::handle v);

// A scene key's value in Python (float, int, bool, str, (x, y, z), a list of them).
py::object key_value(const scene_keys::Key& key, const SceneSpec& spec);
// Sets `full_key` in `spec` to the Python value, through the scene table (set_scene_key: the
// loader's checks and messages, "WHERE: ..."); lahaut.SceneError on any refusal.
void set_key_value(SceneSpec& spec, const std::string& full_key, py::handle value, const std::string& where);

}  // namespace lahaut::python
