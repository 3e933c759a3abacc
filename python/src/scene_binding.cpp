// lahaut.Scene and lahaut.scene_names(): a scene by name or file (resolve_scene, as --scene
// takes it), edited key by key through the scene table, written as TOML.
#include <filesystem>

#include "arguments.hpp"
#include "bindings.hpp"
#include "physics/scene_keys.hpp"
#include "physics/scene_key_set.hpp"
#include "physics/scene_toml.hpp"
#include "physics/scenes/scene_registry.hpp"

namespace lahaut::python {
namespace {

// A SceneError for a file that is not there becomes FileNotFoundError, with the same message.
SceneSpec load(const std::string& name_or_path, bool file_only) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(name_or_path, ec);
  try {
    return file_only ? load_scene_file(name_or_path) : resolve_scene(name_or_path);
  } catch (const SceneError& e) {
    const bool looks_like_file = file_only || name_or_path.ends_with(".toml");
    if (looks_like_file && !exists) raise(PyExc_FileNotFoundError, e.what());
    throw;
  }
}

std::string where(const PyScene& s) { return "scene " + s.spec.name; }

}  // namespace

void register_scene(py::module_& m) {
  m.def(
      "scene_names",
      [] {
        std::vector<std::string> names;
        for (const SceneEntry& e : scene_registry()) names.push_back(e.name);
        return names;
      },
      "The registered scene names (seed, balloon, up, film, ...), in the registry's order.");
  m.def(
      "scene_keys",
      [] {
        std::vector<std::string> keys;
        for (const scene_keys::Key& k : scene_keys::table()) keys.push_back(k.full_name());
        return keys;
      },
      "Every key a scene has (\"dt\", \"balloons.count\", ...), in the scene table's order.");

  py::class_<PyScene>(m, "Scene", R"(A scene: every parameter of a run, keyed as in a scene file.

Scene(name) takes what `lahaut step --scene` takes: a registered name (see scene_names())
or a .toml file. scene["balloons.count"] = 50 sets a key with the scene file's checks and
messages (lahaut.SceneError, a ValueError, on a bad key or value; the scene is unchanged).
A Simulation copies the scene: changing it afterwards does not change a running simulation.)")
      .def(py::init([](py::handle name) { return PyScene{load(path_arg(name, "Scene: name"), false)}; }),
           py::arg("name"), "A registered scene, or a .toml file (FileNotFoundError if it is not there).")
      .def_static(
          "load", [](py::handle path) { return PyScene{load(path_arg(path, "Scene.load: path"), true)}; },
          py::arg("path"),
          "A scene file (.toml, may `extends` a named scene): FileNotFoundError when it is not there, "
          "lahaut.SceneError naming file, line and key when it does not load.")
      .def_static(
          "from_toml",
          [](const std::string& text, const std::string& source) {
            return PyScene{load_scene_string(text, source, std::filesystem::current_path())};
          },
          py::arg("text"), py::arg("source") = "<string>",
          "A scene from TOML text (as to_toml() writes it); `source` names it in messages.")
      .def_property_readonly("name", [](const PyScene& s) { return s.spec.name; }, "The scene's name.")
      .def("__getitem__",
           [](const PyScene& s, const std::string& key) {
             return key_value(find_scene_key(key, where(s)), s.spec);
           },
           py::arg("key"), "The value of a key (\"balloons.count\"); lahaut.SceneError for an unknown key.")
      .def("__setitem__",
           [](PyScene& s, const std::string& key, py::handle value) { set_key_value(s.spec, key, value, where(s)); },
           py::arg("key"), py::arg("value"),
           "Sets a key as a scene file's line would: the same type and range checks and messages.")
      .def("__contains__",
           [](const PyScene&, const std::string& key) {
             const size_t dot = key.find('.');
             return dot == std::string::npos ? scene_keys::find("", key) != nullptr
                                             : scene_keys::find(key.substr(0, dot), key.substr(dot + 1)) != nullptr;
           })
      .def("keys", [](const PyScene&) { return py::module_::import("lahaut").attr("scene_keys")(); },
           "Every key, in the scene table's order (the same for every scene).")
      .def("to_toml", [](const PyScene& s) { return scene_to_toml(s.spec); },
           "The whole scene as TOML, every key given: Scene.from_toml() or a file reads it back.")
      .def("copy", [](const PyScene& s) { return PyScene{s.spec}; }, "An independent copy.")
      .def("__copy__", [](const PyScene& s) { return PyScene{s.spec}; })
      .def("__deepcopy__", [](const PyScene& s, py::handle) { return PyScene{s.spec}; })
      .def("__eq__",
           [](const PyScene& a, py::handle b) {
             return py::isinstance<PyScene>(b) && scene_equal(a.spec, b.cast<const PyScene&>().spec);
           })
      // Pickled as its TOML (every key), so a Scene travels to a process pool or a Dask worker.
      .def(py::pickle([](const PyScene& s) { return scene_to_toml(s.spec); },
                      [](const std::string& text) {
                        return PyScene{load_scene_string(text, "<pickled scene>", std::filesystem::current_path())};
                      }))
      .def("__repr__", [](const PyScene& s) { return "<lahaut.Scene '" + s.spec.name + "'>"; });
}

}  // namespace lahaut::python
