// _lahaut_render: the optional drawing half of the Python module, apart so that `lahaut` itself
// links no GL. lahaut.render(sim, ...) imports it on first use; it draws the simulation's
// snapshots as `lahaut render` does (a hidden GLFW window's OpenGL 3.3 context, a 4x MSAA
// offscreen frame, SceneRenderer) and returns the pixels. The context and the renderer are made
// once per process and kept; a size change makes a new frame.
#include <pybind11/numpy.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "../src/arguments.hpp"
#include "../src/bindings.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/offscreen_target.hpp"
#include "render/render_error.hpp"
#include "render/scene_renderer.hpp"

namespace lahaut::python {
namespace {

constexpr int kMaxSide = 8192;  // as `lahaut render` allows

struct Drawing {
  render::GlContext context{render::ContextOptions{}};
  render::SceneRenderer scene{render::RendererOptions{}};
  std::optional<render::OffscreenTarget> target;
  std::vector<uint8_t> pixels;
};

// Made on the first call that can make a context, then kept for the process (never destroyed:
// at exit the interpreter and GLFW would be torn down in no useful order).
Drawing& drawing() {
  static Drawing* d = nullptr;
  if (!d) d = new Drawing();  // RenderError(kNoContextMessage) without a display
  return *d;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

py::array_t<uint8_t> draw(py::object sim_obj, py::handle width_obj, py::handle height_obj, const std::string& camera) {
  PySimulation& s = sim_obj.cast<PySimulation&>();
  s.check_idle("render");
  const int width = static_cast<int>(integer_arg(width_obj, "render: width", 1, kMaxSide));
  const int height = static_cast<int>(integer_arg(height_obj, "render: height", 1, kMaxSide));
  const auto& names = render::camera_preset_names();
  if (std::find(names.begin(), names.end(), camera) == names.end())
    raise(PyExc_ValueError, "render: unknown camera '" + camera + "' (expected " + joined(names) + ")");
  try {
    Drawing& d = drawing();
    d.context.make_current();
    if (!d.target || d.target->width() != width || d.target->height() != height) {
      d.target.reset();
      d.target.emplace(width, height, 4);
    }
    const Simulation& sim = *s.sim;
    d.scene.set_stage(render::stage_from_spec(sim.spec()));
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const render::Camera cam = *render::camera_preset(camera, sim.snapshot(), aspect);
    d.target->bind();
    d.scene.draw(sim.snapshot(), cam, {0, 0, width, height}, &sim.anim_snapshot());
    d.target->read_rgb(d.pixels);
  } catch (const render::RenderError& e) {
    raise(error_type(), std::string("render: ") + e.what());
  } catch (const std::exception& e) {  // a mesh or shader that does not load (AssetError)
    raise(error_type(), std::string("render: ") + e.what());
  }
  py::array_t<uint8_t> out({height, width, 3});
  std::copy(drawing().pixels.begin(), drawing().pixels.end(), out.mutable_data());
  return out;
}

}  // namespace
}  // namespace lahaut::python

namespace py = pybind11;

PYBIND11_MODULE(_lahaut_render, m) {
  m.doc() = "The renderer behind lahaut.render (imported by it; links OpenGL).";
  lahaut::python::adopt_errors(py::module_::import("lahaut"));  // its Simulation type and its errors
  m.def("render", &lahaut::python::draw, py::arg("sim"), py::arg("width"), py::arg("height"), py::arg("camera"));
  m.def("camera_names", &lahaut::render::camera_preset_names);
}
