// The one table of scene parameters: for each TOML key its table, name, the SceneSpec member it
// reads and writes, its unit, the range a sane value lies in, whether it is live (takes effect
// without a rebuild) and, when the sandbox shows it, its slider hints. Its default is the
// SceneSpec default (default_text). The loader, the writer, validate_scene, scene_equal, both
// backends' live update (copy_live), the sandbox's parameter panels and the docs test all walk
// this table, so a parameter is declared once.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "scene_spec.hpp"

namespace lahaut::scene_keys {

// Accessors are captureless lambdas turned into function pointers: they reach nested members
// (s.house.mass) that a single pointer-to-member cannot.
template <class T>
using Ref = T& (*)(SceneSpec&);
// float and glm::vec3: the animation layer's parameters ([flock], [exhaust]) are single precision.
using Accessor = std::variant<Ref<double>, Ref<int>, Ref<uint64_t>, Ref<bool>, Ref<std::string>,
                              Ref<Vec3>, Ref<std::vector<Vec3>>, Ref<float>, Ref<glm::vec3>,
                              Ref<std::vector<Vec2>>>;

// Where a number (or every component of a vector) must lie; non-finite is always refused.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string describe() const;  // "> 0", ">= 0", "in (0, 1]", ...
};

inline constexpr Range kAny{};
inline constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false};
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false};
inline constexpr Range kUnit{0.0, 1.0, false, false};
inline constexpr Range kUnitOpenLow{0.0, 1.0, true, false};
constexpr Range at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }

// Float is a double or a float member, Vec3 a Vec3 or a glm::vec3; Colour a glm::vec3 colour;
// SizeList an array of [w, h] (curtains.sizes), each component in the key's range.
enum class Kind { Float, Int, Seed, Bool, String, Vec3, Vec3List, Palette, Colour, SizeList };

// How the sandbox shows a key: a slider (a checkbox for a boolean, three sliders "LABEL x/y/z"
// for an [x, y, z] key) in `panel`. A key without a panel is set from the scene file only.
struct Slider {
  std::string_view panel;  // "House", "Balloons", ...; "" for none
  const char* label = "";
  double min = 0.0, max = 1.0;  // slider range (widened to hold the scene's own value)
  const char* format = "%.3g";  // printf format of the value
  bool logarithmic = false;     // for quantities that span decades (stiffness, lift)
  const char* tooltip = "";     // what it does
};

struct Key {
  std::string_view table;  // "" for top-level keys
  std::string_view name;
  Accessor ref;
  std::string_view unit;
  Range range = kAny;
  bool palette = false;  // colours (a Vec3List or a glm::vec3): also accepts "#rrggbb" strings
  // Live: Backend::update_params and Simulation::apply_live_params honour a new value without a
  // rebuild (on every backend that uses the key at all). Not live: it acts at the next build.
  bool live = false;
  Slider slider{};

  // Builders for the table's rows: LAHAUT_KEY(...).make_live().in_panel({...}).
  Key make_live() const {
    Key k = *this;
    k.live = true;
    return k;
  }
  Key in_panel(const Slider& s) const {
    Key k = make_live();  // a slider moves the running scene: only live keys have one
    k.slider = s;
    return k;
  }
  bool has_panel() const { return !slider.panel.empty(); }

  Kind kind() const;
  std::string full_name() const;       // "balloons.count", or "dt" at the top level
  std::string_view type_name() const;  // as docs/scenes.md writes it: "float", "integer", ...
  std::string default_text() const;    // its value in SceneSpec{}, as the writer writes it

  template <class F>
  decltype(auto) visit(SceneSpec& s, F&& f) const {
    return std::visit([&](auto get) -> decltype(auto) { return f(get(s)); }, ref);
  }
  // The writer and the comparisons only read; the accessors are shared with the loader.
  template <class F>
  decltype(auto) visit(const SceneSpec& s, F&& f) const {
    return std::visit(
        [&](auto get) -> decltype(auto) {
          return f(std::as_const(get(const_cast<SceneSpec&>(s))));
        },
        ref);
  }
  template <class F>
  decltype(auto) visit_pair(const SceneSpec& a, const SceneSpec& b, F&& f) const {
    return std::visit(
        [&](auto get) -> decltype(auto) {
          return f(std::as_const(get(const_cast<SceneSpec&>(a))),
                   std::as_const(get(const_cast<SceneSpec&>(b))));
        },
        ref);
  }
};

// Every key: top-level keys, then the tables (a table's rows may come in more than one block;
// the writer gathers them, in the order the tables first appear).
const std::vector<Key>& table();
// Names of the tables, each once, in the order they first appear ("house", "balloons", ...).
const std::vector<std::string_view>& table_names();
const Key* find(std::string_view table, std::string_view name);

// validate_scene with a location per key: `where_of("house.mass")` gives the message prefix,
// so that a file loader can name the file and line that set the value.
void validate(const SceneSpec& spec,
              const std::function<std::string(std::string_view key)>& where_of);

// Shortest text that reads back to the same double ("0.1", "1e+20", "inf").
std::string format_double(double v);
// The same for a float ("0.2", not the double 0.20000000298023224).
std::string format_float(float v);

// The key's value in `spec` as TOML text ("0.1", "[1.0, 0.0, 0.0]", "\"uniform\""): what the
// writer writes (scene_write.cpp).
std::string value_text(const Key& key, const SceneSpec& spec);

// Copies every live key's value from `from` to `to`: the one list of what a running scene may
// change, shared by both backends' update_params and the simulation.
void copy_live(const SceneSpec& from, SceneSpec& to);

}  // namespace lahaut::scene_keys
