// The sandbox's parameter panels, generated from the scene key table (physics/scene_keys.hpp):
// each key with slider hints (Key::slider) gives one row here, three ("LABEL x/y/z") for an
// [x, y, z] key, in the table's order; the sandbox's own time scale is the one row of its own.
// Nothing is retyped: a key gains a slider by gaining a panel in scene_keys.cpp. The panels are
// drawn by walking these rows (panel_params.cpp). GL-free.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "physics/scene_keys.hpp"
#include "physics/scene_spec.hpp"

namespace lahaut::sandbox {

// Everything a slider may move without a rebuild: the scene's live parameters, the flock's and
// the exhaust's included (handed to Simulation::apply_live_params), and the sandbox's own time
// scale.
struct Tunables {
  SceneSpec scene;
  double time_scale = 1.0;  // simulated seconds per wall second
};

// What a row draws: a slider of a float (or of one component of an [x, y, z]), of an integer,
// or a checkbox.
enum class Widget { Slider, IntSlider, Checkbox };

struct ParamRow {
  std::string_view panel;          // "House", "Balloons", ...
  std::string label;               // "lift", "wind x"
  const scene_keys::Key* key;      // the scene key it moves; nullptr for the sandbox's own
  int component;                   // 0, 1, 2 of an [x, y, z] key; -1 otherwise
  double min, max;                 // slider range (widened to hold the scene's own value)
  const char* format;              // printf format of the value
  bool logarithmic;                // for quantities that span decades (stiffness, lift)
  const char* tooltip;             // what it does
  Widget widget = Widget::Slider;

  std::string key_name() const { return key ? key->full_name() : std::string(); }
  double get(const Tunables& t) const;
  void set(Tunables& t, double v) const;  // integers are rounded, booleans are v != 0
};

// Panels in display order: the key table's panels as they first appear, then "Time".
const std::vector<std::string_view>& param_panels();
const std::vector<ParamRow>& param_rows();

// Why a row moves nothing in `scene`, or nullptr when it acts: balloons.lift is the seed model's
// lift on the house, which house.lift_model = "tethers" does not use (buoyancy lifts there). The
// panel draws such a row greyed out with the reason, so that a slider never silently does nothing.
inline const char* inert_reason(const ParamRow& r, const SceneSpec& scene) {
  if (r.key_name() == "balloons.lift" && scene.house.lift_model == "tethers")
    return "No effect here: under house.lift_model = \"tethers\" the balloons lift the house "
           "through their strings (balloons.buoyancy), not by this lift.";
  return nullptr;
}

// Copies the panel's values from `defaults` (the scene as loaded) into `t`.
void reset_panel(std::string_view panel, Tunables& t, const Tunables& defaults);
// True when any of the panel's values differs from its default.
bool panel_changed(std::string_view panel, const Tunables& t, const Tunables& defaults);

// Implementation (header-only: the sandbox tests compile it without the GUI).

namespace detail {

template <class F>
inline void visit_number(const ParamRow& r, Tunables& t, F&& f) {
  if (!r.key) {
    f(t.time_scale);
    return;
  }
  r.key->visit(t.scene, [&](auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, glm::vec3>)
      f(v[r.component]);
    else if constexpr (std::is_arithmetic_v<T>)
      f(v);
  });
}

inline std::vector<ParamRow> make_rows() {
  std::vector<ParamRow> rows;
  for (const scene_keys::Key& k : scene_keys::table()) {
    if (!k.has_panel()) continue;
    const scene_keys::Slider& s = k.slider;
    ParamRow r{s.panel, s.label, &k, -1, s.min, s.max, s.format, s.logarithmic, s.tooltip};
    switch (k.kind()) {
      case scene_keys::Kind::Int:
        r.widget = Widget::IntSlider;
        break;
      case scene_keys::Kind::Bool:
        r.widget = Widget::Checkbox;
        break;
      default:
        break;
    }
    if (k.kind() == scene_keys::Kind::Vec3) {  // also a glm::vec3 (no colour has a slider)
      for (int c = 0; c < 3; ++c) {
        ParamRow rc = r;
        rc.label = std::string(s.label) + " " + "xyz"[c];
        rc.component = c;
        rows.push_back(rc);
      }
    } else {
      rows.push_back(r);
    }
  }
  rows.push_back(ParamRow{"Time", "time scale", nullptr, -1, 0.0, 4.0, "%.2fx", false,
                          "Simulated seconds per wall second. 1 is real time; the physics still "
                          "takes\nfixed steps of the scene's dt, only more or fewer of them per "
                          "frame."});
  return rows;
}

}  // namespace detail

inline double ParamRow::get(const Tunables& t) const {
  double out = 0.0;
  detail::visit_number(*this, const_cast<Tunables&>(t), [&](auto& v) { out = static_cast<double>(v); });
  return out;
}

inline void ParamRow::set(Tunables& t, double value) const {
  detail::visit_number(*this, t, [&](auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, bool>)
      v = value != 0.0;
    else if constexpr (std::is_integral_v<T>)
      v = static_cast<T>(std::llround(value));
    else
      v = static_cast<T>(value);
  });
}

inline const std::vector<ParamRow>& param_rows() {
  static const std::vector<ParamRow> rows = detail::make_rows();
  return rows;
}

inline const std::vector<std::string_view>& param_panels() {
  static const std::vector<std::string_view> panels = [] {
    std::vector<std::string_view> out;
    for (const ParamRow& r : param_rows())
      if (std::find(out.begin(), out.end(), r.panel) == out.end()) out.push_back(r.panel);
    return out;
  }();
  return panels;
}

inline void reset_panel(std::string_view panel, Tunables& t, const Tunables& defaults) {
  for (const ParamRow& r : param_rows())
    if (r.panel == panel) r.set(t, r.get(defaults));
}

inline bool panel_changed(std::string_view panel, const Tunables& t, const Tunables& defaults) {
  for (const ParamRow& r : param_rows())
    if (r.panel == panel && r.get(t) != r.get(defaults)) return true;
  return false;
}

}  // namespace lahaut::sandbox
