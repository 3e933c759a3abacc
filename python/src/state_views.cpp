// The state as numpy arrays without copying: read-only views into the Simulation's snapshots
// (WorldSnapshot, AnimSnapshot), strided over their structs. Each view's base holds the
// Simulation and the shared HeldSnapshots, so the memory outlives the next step (the
// simulation hands its snapshots over before it may reallocate them: PySimulation::release_views).
#include <pybind11/numpy.h>

#include <cstddef>

#include "bindings.hpp"

namespace lahaut::python {
namespace {

struct HouseState { py::object sim; };
struct BalloonsState { py::object sim; };
struct StringsState { py::object sim; };
struct BirdsState { py::object sim; };

PySimulation& of(const py::object& sim) { return sim.cast<PySimulation&>(); }

// A read-only array over memory of the current snapshots, kept alive by its base.
py::array view(const py::object& sim_obj, py::dtype dtype, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides, const void* data) {
  PySimulation& s = of(sim_obj);
  s.check_idle("reading the state");
  auto* keep = new std::shared_ptr<HeldSnapshots>(s.held);
  py::capsule held(keep, [](void* p) { delete static_cast<std::shared_ptr<HeldSnapshots>*>(p); });
  py::tuple base = py::make_tuple(sim_obj, held);
  static const float kNothing[4] = {};  // numpy wants a pointer even for an empty array
  py::array a(std::move(dtype), std::move(shape), std::move(strides), data ? data : kNothing, base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

const WorldSnapshot& world(const py::object& sim) { return of(sim).sim->snapshot(); }
const AnimSnapshot& anim(const py::object& sim) { return of(sim).sim->anim_snapshot(); }

// (N, width) float32 over member `offset` of N structs of `stride` bytes from `base`.
py::array rows(const py::object& sim, const void* first, size_t n, size_t stride, size_t offset, int width) {
  const auto* p = first ? static_cast<const std::byte*>(first) + offset : nullptr;
  if (width == 1) return view(sim, py::dtype::of<float>(), {py::ssize_t(n)}, {py::ssize_t(stride)}, p);
  return view(sim, py::dtype::of<float>(), {py::ssize_t(n), width}, {py::ssize_t(stride), 4}, p);
}

template <class T>
py::array balloon_field(const py::object& sim, size_t offset, int width) {
  const auto& b = world(sim).balloons;
  return rows(sim, b.data(), b.size(), sizeof(BalloonView), offset, width);
}

py::array bird_field(const py::object& sim, size_t offset, int width) {
  const auto& b = anim(sim).birds;
  return rows(sim, b.data(), b.size(), sizeof(AnimBird), offset, width);
}

// The house's vector `which` (0 position, 1 velocity, 2 size, 3 thrust) from the held copy.
py::array house(const py::object& sim, int which) {
  PySimulation& s = of(sim);
  HeldSnapshots& h = *s.held;
  if (!h.house_copied) {
    const WorldSnapshot& w = s.sim->snapshot();
    h.house[0] = w.house_position, h.house[1] = w.house_velocity, h.house[2] = w.house_size, h.house[3] = w.thrust;
    h.house_copied = true;
  }
  return view(sim, py::dtype::of<float>(), {3}, {4}, &h.house[which].x);
}

py::array points(const py::object& sim, const glm::vec3* first, std::vector<py::ssize_t> shape) {
  std::vector<py::ssize_t> strides(shape.size(), 0);
  py::ssize_t s = 4;
  for (size_t i = shape.size(); i-- > 0;) strides[i] = s, s *= shape[i];
  return view(sim, py::dtype::of<float>(), std::move(shape), std::move(strides), first);
}

}  // namespace

void register_views(py::module_& m) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::quat) == 4 * sizeof(float));
  static_assert(sizeof(bool) == 1);

  py::class_<HouseState>(m, "HouseState",
                         "sim.house: the house's state (float32 read-only views of a copy taken once per step).")
      .def_property_readonly("position", [](const HouseState& h) { return house(h.sim, 0); },
                             "(3,) the centre of the house's base.")
      .def_property_readonly("velocity", [](const HouseState& h) { return house(h.sim, 1); },
                             "(3,) its velocity.")
      .def_property_readonly(
          "orientation",
          [](const HouseState&) {
            py::array_t<float> q(4);
            float* d = q.mutable_data();
            d[0] = d[1] = d[2] = 0.0f, d[3] = 1.0f;
            q.attr("flags").attr("writeable") = false;
            return q;
          },
          "(4,) (x, y, z, w): always the identity, since the house only translates on both backends "
          "(a new array, not a view).")
      .def_property_readonly("size", [](const HouseState& h) { return house(h.sim, 2); },
                             "(3,) the house box's size.")
      .def_property_readonly("thrust", [](const HouseState& h) { return house(h.sim, 3); },
                             "(3,) the thrust acting on it (the motor, capped).");

  py::class_<BalloonsState>(m, "BalloonsState",
                            "sim.balloons: every balloon, attached and free (float32 views, read-only).")
      .def("__len__", [](const BalloonsState& b) { return world(b.sim).balloons.size(); })
      .def_property_readonly("positions", [](const BalloonsState& b) {
            return balloon_field<float>(b.sim, offsetof(BalloonView, position), 3); }, "(N, 3) big sphere centres.")
      .def_property_readonly("orientations", [](const BalloonsState& b) {
            return balloon_field<float>(b.sim, offsetof(BalloonView, orientation), 4); },
            "(N, 4) (x, y, z, w) quaternions rotating +y onto each balloon's axis.")
      .def_property_readonly("velocities", [](const BalloonsState& b) {
            return balloon_field<float>(b.sim, offsetof(BalloonView, velocity), 3); }, "(N, 3).")
      .def_property_readonly("radii", [](const BalloonsState& b) {
            return balloon_field<float>(b.sim, offsetof(BalloonView, radius), 1); }, "(N,) big sphere radii.")
      .def_property_readonly("colors", [](const BalloonsState& b) {
            return balloon_field<float>(b.sim, offsetof(BalloonView, color), 3); }, "(N, 3) linear RGB.")
      .def_property_readonly("attached", [](const BalloonsState& b) {
            const auto& v = world(b.sim).balloons;
            const auto* p = v.empty() ? nullptr : reinterpret_cast<const std::byte*>(v.data()) + offsetof(BalloonView, attached);
            return view(b.sim, py::dtype::of<bool>(), {py::ssize_t(v.size())}, {py::ssize_t(sizeof(BalloonView))}, p);
          }, "(N,) bool: still tied to the house.");

  py::class_<StringsState>(m, "StringsState", R"(sim.strings: the balloons' strings as polylines (float32 views, read-only).

A sleeping string (custom backend, strings.sleep) has 2 points, an awake one every particle, so
the strings are packed: packed (M, 3) with offsets (N + 1,), string i being
packed[offsets[i]:offsets[i + 1]] (strings[i]). points is (N, P, 3) when every string has P points.)")
      .def("__len__", [](const StringsState& s) { return world(s.sim).string_offsets.size() - 1; })
      .def("__getitem__", [](const StringsState& s, long long i) {
            const WorldSnapshot& w = world(s.sim);
            const long long n = static_cast<long long>(w.string_offsets.size()) - 1;
            if (i < 0) i += n;
            if (i < 0 || i >= n) raise(PyExc_IndexError, "strings[" + std::to_string(i) + "]: there are " + std::to_string(n) + " strings");
            const uint32_t a = w.string_offsets[i], b = w.string_offsets[i + 1];
            return points(s.sim, w.string_points.data() + a, {py::ssize_t(b - a), 3});
          }, "(P_i, 3) string i's points, knot end first.")
      .def_property_readonly("packed", [](const StringsState& s) {
            const WorldSnapshot& w = world(s.sim);
            return points(s.sim, w.string_points.data(), {py::ssize_t(w.string_points.size()), 3}); }, "(M, 3) every string's points, one after another.")
      .def_property_readonly("offsets", [](const StringsState& s) {
            const auto& o = world(s.sim).string_offsets;
            return view(s.sim, py::dtype::of<uint32_t>(), {py::ssize_t(o.size())}, {4}, o.data()); }, "(N + 1,) uint32: where each string starts in packed.")
      .def_property_readonly("points", [](const StringsState& s) {
            const WorldSnapshot& w = world(s.sim);
            const size_t n = w.string_offsets.size() - 1;
            const size_t p = n == 0 ? 0 : w.string_offsets[1];
            for (size_t i = 0; i < n; ++i)
              if (w.string_offsets[i + 1] - w.string_offsets[i] != p)
                raise(error_type(), "strings.points: the strings have different point counts (a sleeping string has 2); use strings.packed and strings.offsets, or strings[i]");
            return points(s.sim, w.string_points.data(), {py::ssize_t(n), py::ssize_t(p), 3});
          }, "(N, P, 3) when every string has P points; lahaut.Error otherwise (see packed).");

  py::class_<BirdsState>(m, "BirdsState", "sim.birds: the flock (float32 views, read-only).")
      .def("__len__", [](const BirdsState& b) { return anim(b.sim).birds.size(); })
      .def_property_readonly("positions", [](const BirdsState& b) { return bird_field(b.sim, offsetof(AnimBird, position), 3); }, "(B, 3).")
      .def_property_readonly("velocities", [](const BirdsState& b) { return bird_field(b.sim, offsetof(AnimBird, velocity), 3); }, "(B, 3).")
      .def_property_readonly("orientations", [](const BirdsState& b) { return bird_field(b.sim, offsetof(AnimBird, orientation), 4); },
                             "(B, 4) (x, y, z, w): the bird's +z (beak) forward, +y up.")
      .def_property_readonly("flaps", [](const BirdsState& b) { return bird_field(b.sim, offsetof(AnimBird, flap), 1); },
                             "(B,) wing morph weight: 0 up, 1 down.");

}

py::object state_object(py::object sim, std::string_view which) {
  if (which == "house") return py::cast(HouseState{sim});
  if (which == "balloons") return py::cast(BalloonsState{sim});
  if (which == "strings") return py::cast(StringsState{sim});
  if (which == "birds") return py::cast(BirdsState{sim});
  py::list out;  // curtains: one (rows, cols, 3) view each
  for (const CurtainView& c : world(sim).curtains) {
    if (c.points.size() != static_cast<size_t>(c.rows) * c.cols)
      raise(error_type(), "curtains: a curtain's points are not rows x cols");
    out.append(points(sim, c.points.data(), {c.rows, c.cols, 3}));
  }
  return out;
}

}  // namespace lahaut::python
