// Argument checks, and Python values to and from scene keys: a Python value becomes the TOML
// value a scene file would hold (an int a TOML integer, a float a TOML float, a list an array),
// so the scene table's loader checks it with its own messages; nothing is converted here that
// the loader would refuse.
#include "arguments.hpp"

#include <climits>
#include <cmath>
#include <memory>

#include "physics/scene_error.hpp"
#include "physics/scene_key_set.hpp"

namespace lahaut::python {
namespace {

bool is_numpy(py::handle v, const char* type) {
  // Leaked on purpose: a static py::object would be released after the interpreter is gone.
  static const py::handle np = py::module_::import("numpy").release();
  return py::isinstance(v, np.attr(type));
}

bool is_bool(py::handle v) { return PyBool_Check(v.ptr()) || is_numpy(v, "bool_"); }
bool is_integer(py::handle v) { return !is_bool(v) && (PyLong_Check(v.ptr()) || is_numpy(v, "integer")); }
bool is_float(py::handle v) { return PyFloat_Check(v.ptr()) || is_numpy(v, "floating"); }
bool is_sequence(py::handle v) {
  return PyList_Check(v.ptr()) || PyTuple_Check(v.ptr()) || is_numpy(v, "ndarray");
}

std::string text(py::handle v) { return py::str(v).cast<std::string>(); }
double as_double(py::handle v) { return PyFloat_AsDouble(v.ptr()); }
// An integer's value, or overflow != 0 when it does not fit in a long long.
long long as_long_long(py::handle v, int& overflow) {
  const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  if (!i) throw py::error_already_set();
  return PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
}

// The value as TOML, or nullptr for a Python type no scene file could hold.
std::unique_ptr<toml::node> toml_of(py::handle v, const scene_keys::Key& key) {
  if (is_bool(v)) return std::make_unique<toml::value<bool>>(PyObject_IsTrue(v.ptr()) == 1);
  if (is_integer(v)) {
    int overflow = 0;
    const long long x = as_long_long(v, overflow);
    // TOML integers stop at 2^63 - 1; a larger seed goes as the decimal string the loader takes.
    if (overflow != 0) return std::make_unique<toml::value<std::string>>(text(v));
    return std::make_unique<toml::value<int64_t>>(x);
  }
  if (is_float(v)) return std::make_unique<toml::value<double>>(as_double(v));
  if (PyUnicode_Check(v.ptr())) return std::make_unique<toml::value<std::string>>(v.cast<std::string>());
  if (is_sequence(v)) {
    const py::object items = is_numpy(v, "ndarray") ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
    auto a = std::make_unique<toml::array>();
    for (py::handle item : items) {
      std::unique_ptr<toml::node> n = toml_of(item, key);
      if (!n) return nullptr;
      if (auto* sub = n->as_array()) a->push_back(std::move(*sub));
      else if (auto* d = n->as_floating_point()) a->push_back(d->get());
      else if (auto* k = n->as_integer()) a->push_back(k->get());
      else if (auto* b = n->as_boolean()) a->push_back(b->get());
      else if (auto* s = n->as_string()) a->push_back(s->get());
    }
    return a;
  }
  return nullptr;
}

py::tuple tuple3(double x, double y, double z) { return py::make_tuple(x, y, z); }

}  // namespace

std::string type_name(py::handle v) {
  const py::handle t = py::type::handle_of(v);
  const std::string mod = py::str(t.attr("__module__")), name = py::str(t.attr("__qualname__"));
  return mod == "builtins" ? name : mod + "." + name;
}

long long integer_arg(py::handle v, const std::string& what, long long lo, long long hi) {
  if (!is_integer(v)) raise(PyExc_TypeError, what + " must be an integer, got " + type_name(v));
  int overflow = 0;
  const long long x = as_long_long(v, overflow);
  const std::string range = hi == LLONG_MAX ? ">= " + std::to_string(lo)
                                             : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (overflow != 0 || x < lo || x > hi) raise(PyExc_ValueError, what + " must be " + range + ", got " + text(v));
  return x;
}

glm::dvec3 vec3_arg(py::handle v, const std::string& what) {
  const std::string want = what + " must be (x, y, z), three finite numbers";
  if (!is_sequence(v)) raise(PyExc_TypeError, want + ", got " + type_name(v));
  const py::object items = is_numpy(v, "ndarray") ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
  if (py::len(items) != 3) raise(PyExc_ValueError, want + ", got " + std::to_string(py::len(items)) + " elements");
  glm::dvec3 out;
  int i = 0;
  for (py::handle item : items) {
    if (!is_float(item) && !is_integer(item)) raise(PyExc_TypeError, want + ", got a " + type_name(item));
    out[i] = as_double(item);
    if (!std::isfinite(out[i])) raise(PyExc_ValueError, want + ", got " + text(item));
    ++i;
  }
  return out;
}

std::string path_arg(py::handle v, const std::string& what) {
  if (!PyUnicode_Check(v.ptr()) && !py::hasattr(v, "__fspath__"))
    raise(PyExc_TypeError, what + " must be a path (str or os.PathLike), got " + type_name(v));
  const py::object p = py::module_::import("os").attr("fspath")(v);
  if (!PyUnicode_Check(p.ptr())) raise(PyExc_TypeError, what + " must be a str path, got " + type_name(p));
  return p.cast<std::string>();
}

py::object key_value(const scene_keys::Key& key, const SceneSpec& spec) {
  return key.visit(spec, [&](const auto& m) -> py::object {
    using T = std::decay_t<decltype(m)>;
    if constexpr (std::is_same_v<T, Vec3>) {
      return tuple3(m.x, m.y, m.z);
    } else if constexpr (std::is_same_v<T, glm::vec3>) {
      // A float's shortest text read as a double: 0.2 reads back as 0.2, not 0.20000000298.
      return tuple3(std::stod(scene_keys::format_float(m.x)), std::stod(scene_keys::format_float(m.y)),
                    std::stod(scene_keys::format_float(m.z)));
    } else if constexpr (std::is_same_v<T, float>) {
      return py::float_(std::stod(scene_keys::format_float(m)));
    } else if constexpr (std::is_same_v<T, std::vector<Vec3>>) {
      py::list out;
      for (const Vec3& p : m) out.append(tuple3(p.x, p.y, p.z));
      return out;
    } else if constexpr (std::is_same_v<T, std::vector<Vec2>>) {
      py::list out;
      for (const Vec2& p : m) out.append(py::make_tuple(p.x, p.y));
      return out;
    } else {
      return py::cast(m);
    }
  });
}

void set_key_value(SceneSpec& spec, const std::string& full_key, py::handle value, const std::string& where) {
  const scene_keys::Key& key = find_scene_key(full_key, where);
  const std::unique_ptr<toml::node> node = toml_of(value, key);
  if (!node)
    throw SceneError(where + ": '" + full_key + "' cannot be a " + type_name(value) + " (" +
                     std::string(key.type_name()) + " expected)");
  set_scene_key(spec, full_key, *node, where);
}

}  // namespace lahaut::python
