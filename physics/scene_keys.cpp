// The scene key table (see scene_keys.hpp) and the comparison built on it.
#include "scene_keys.hpp"

#include <charconv>
#include <cmath>

#include "scene_toml.hpp"

namespace lahaut::scene_keys {

namespace {

// Units are the scene's own (the seed's "scene units"): L length, M mass, s time, F force = M
// L/s^2.
#define LAHAUT_KEY(TABLE, NAME, MEMBER, ...)                                                 \
  Key {                                                                                      \
    TABLE, NAME, +[](SceneSpec& s) -> decltype((s.MEMBER)) { return s.MEMBER; }, __VA_ARGS__ \
  }

const std::vector<Key> kTable = {
    LAHAUT_KEY("", "name", name, "-"),
    LAHAUT_KEY("", "description", description, "-"),
    LAHAUT_KEY("", "units", units, "-"),
    LAHAUT_KEY("", "gravity", gravity, "L/s^2").make_live(),
    LAHAUT_KEY("", "dt", dt, "s", kUnitOpenLow),
    LAHAUT_KEY("", "substeps", substeps, "-", closed(1, 1000)),
    LAHAUT_KEY("", "seed", seed, "-"),

    LAHAUT_KEY("house", "mass", house.mass, "M", kPositive),
    LAHAUT_KEY("house", "size", house.size, "L", kPositive),
    LAHAUT_KEY("house", "position", house.position, "L"),
    LAHAUT_KEY("house", "chimney", house.chimney, "L"),
    LAHAUT_KEY("house", "drag", house.drag, "M/s", kNonNegative)
        .in_panel({"House", "drag", 0.0, 10.0, "%.3g", false,
                   "Air drag on the house, F = -drag (v - wind).\nMore: it climbs and drifts "
                   "slower and settles sooner."}),
    LAHAUT_KEY("house", "fixed", house.fixed, "-"),

    LAHAUT_KEY("balloons", "count", balloons.count, "-", kNonNegative),
    LAHAUT_KEY("balloons", "capacity", balloons.capacity, "-", kNonNegative),
    LAHAUT_KEY("balloons", "radius", balloons.radius, "L", kPositive),
    LAHAUT_KEY("balloons", "scale_min", balloons.scale_min, "-", kPositive),
    LAHAUT_KEY("balloons", "scale_max", balloons.scale_max, "-", kPositive),
    LAHAUT_KEY("balloons", "small_ratio", balloons.small_ratio, "-", kUnitOpenLow),
    LAHAUT_KEY("balloons", "sphere_offset", balloons.sphere_offset, "L", kNonNegative),
    LAHAUT_KEY("balloons", "mass", balloons.mass, "M", kPositive),
    LAHAUT_KEY("balloons", "buoyancy", balloons.buoyancy, "F")
        .in_panel({"Balloons", "buoyancy", 0.0, 20.0, "%.3g", false,
                   "Upward push of the air on each balloon at ground density:\nhow hard the "
                   "balloons pull their strings taut."}),
    LAHAUT_KEY("balloons", "lift", balloons.lift, "F")
        .in_panel({"Balloons", "lift", 0.001, 10.0, "%.4g", true,
                   "Net lift each tethered balloon gives the house at ground density.\n"
                   "The house settles where n * lift * rho(y)/rho0 = its weight."}),
    LAHAUT_KEY("balloons", "drag", balloons.drag, "M/s", kNonNegative)
        .in_panel({"Balloons", "drag", 0.0, 5.0, "%.3g", false,
                   "Air drag on each balloon, F = -drag (v - wind).\nMore: the canopy sways less "
                   "and follows the wind more."}),
    LAHAUT_KEY("balloons", "restitution", balloons.restitution, "-", kUnit)
        .in_panel({"Balloons", "restitution", 0.0, 1.0, "%.2f", false,
                   "Bounce of balloon-balloon contacts: 0 dead, 1 elastic."}),
    LAHAUT_KEY("balloons", "spawn_height", balloons.spawn_height, "L")
        .in_panel({"Balloons", "spawn height", 0.0, 3.0, "%.2f", false,
                   "Added balloons (the add key) appear this far above the chimney."}),
    LAHAUT_KEY("balloons", "spawn_speed", balloons.spawn_speed, "L/s", kNonNegative)
        .in_panel({"Balloons", "spawn speed", 0.0, 5.0, "%.2f", false,
                   "Added balloons leave the chimney at this speed, up and to a random side."}),
    LAHAUT_KEY("balloons", "free_lifetime", balloons.free_lifetime, "s", kNonNegative)
        .in_panel({"Balloons", "free lifetime", 0.0, 30.0, "%.1f s", false,
                   "Seconds a released balloon flies before it leaves the simulation."}),
    LAHAUT_KEY("balloons", "palette", balloons.palette, "linear RGB", kUnit, true).make_live(),

    LAHAUT_KEY("strings", "length", strings.length, "L", kPositive),
    LAHAUT_KEY("strings", "length_jitter", strings.length_jitter, "L", kNonNegative),
    LAHAUT_KEY("strings", "length_profile", strings.length_profile, "-"),
    LAHAUT_KEY("strings", "particles", strings.particles, "-", at_least(2)),
    LAHAUT_KEY("strings", "stiffness", strings.stiffness, "F/L", kNonNegative)
        .in_panel({"Strings", "stiffness", 1.0, 5000.0, "%.4g", true,
                   "Spring constant between neighbouring string particles (zero rest length).\n"
                   "More: tauter strings, less stretch; very high values need a smaller dt."}),
    LAHAUT_KEY("strings", "damping", strings.damping, "1/s", kNonNegative)
        .in_panel({"Strings", "damping", 0.0, 50.0, "%.3g", false,
                   "Damping of the string particles per unit mass, F = -damping m v.\nMore: "
                   "strings stop swinging sooner."}),
    LAHAUT_KEY("strings", "particle_mass", strings.particle_mass, "M", kPositive),
    LAHAUT_KEY("strings", "anchor_spread", strings.anchor_spread, "L", kNonNegative),
    LAHAUT_KEY("strings", "sleep_speed", strings.sleep_speed, "L/s", kNonNegative)
        .in_panel({"Strings", "sleep speed", 0.0, 0.1, "%.4f", false,
                   "Custom backend: a string whose particles all move slower than this (and older\n"
                   "than the sleep age) collapses to its two ends until something wakes it."}),
    LAHAUT_KEY("strings", "sleep_age", strings.sleep_age, "s", kNonNegative)
        .in_panel({"Strings", "sleep age", 0.0, 20.0, "%.1f s", false,
                   "Custom backend: a string sleeps only once awake this long."}),

    // Not live, no slider: neither backend reads rho0 (lift and buoyancy are given at ground
    // density and only rho(y)/rho0 enters), so a slider of it moved nothing (live_keys_test).
    LAHAUT_KEY("air", "density", air.density, "M/L^3", kPositive),
    LAHAUT_KEY("air", "scale_height", air.scale_height, "L", kNonNegative)
        .in_panel({"Air", "scale height", 0.0, 100.0, "%.3g", false,
                   "Height over which the air thins by e: rho(y) = rho0 exp(-y / H).\n"
                   "Higher: the house climbs higher. 0: uniform air (no ceiling)."}),
    LAHAUT_KEY("air", "wind", air.wind, "L/s")
        .in_panel({"Air", "wind", -10.0, 10.0, "%.2f", false,
                   "Wind velocity: x east, y up (an updraft or a downdraft), z towards the default\n"
                   "camera. Drags the house, the balloons and the curtains."}),

    LAHAUT_KEY("curtains", "count", curtains.count, "-", kNonNegative),
    // rows and cols must be >= 2 only when there are curtains: checked in validate_scene.
    LAHAUT_KEY("curtains", "rows", curtains.rows, "-"),
    LAHAUT_KEY("curtains", "cols", curtains.cols, "-"),
    LAHAUT_KEY("curtains", "width", curtains.width, "L", kPositive),
    LAHAUT_KEY("curtains", "height", curtains.height, "L", kPositive),
    LAHAUT_KEY("curtains", "particle_mass", curtains.particle_mass, "M", kPositive),
    LAHAUT_KEY("curtains", "stiffness", curtains.stiffness, "F/L", kNonNegative)
        .in_panel({"Curtains", "stiffness", 1.0, 5000.0, "%.4g", true,
                   "Structural springs of the cloth (neighbours along rows and columns).\nMore: "
                   "the cloth stretches less."}),
    LAHAUT_KEY("curtains", "shear_stiffness", curtains.shear_stiffness, "F/L", kNonNegative)
        .in_panel({"Curtains", "shear", 0.0, 5000.0, "%.4g", false,
                   "Diagonal springs: how much the cloth resists shearing."}),
    LAHAUT_KEY("curtains", "bend_stiffness", curtains.bend_stiffness, "F/L", kNonNegative)
        .in_panel({"Curtains", "bend", 0.0, 5000.0, "%.4g", false,
                   "Springs to neighbours two away: how much the cloth resists folding."}),
    LAHAUT_KEY("curtains", "damping", curtains.damping, "M/s", kNonNegative)
        .in_panel({"Curtains", "damping", 0.0, 3.0, "%.3g", false,
                   "Air friction on each cloth particle, F = -mu v.\nMore: the curtains settle "
                   "sooner and flutter less."}),
    LAHAUT_KEY("curtains", "wind_scale", curtains.wind_scale, "-")
        .in_panel({"Curtains", "wind scale", 0.0, 5.0, "%.2f", false,
                   "Scales the wind pressure S (w.n) n on the cloth, w = wind - house velocity."}),
    LAHAUT_KEY("curtains", "gravity", curtains.gravity, "L/s^2")
        .in_panel({"Curtains", "gravity", 0.0, 20.0, "%.2f", false,
                   "The curtains' own gravity (the original's 9.81): more, they hang straighter."}),
    LAHAUT_KEY("curtains", "max_substep", curtains.max_substep, "s", kPositive),
    LAHAUT_KEY("curtains", "rods", curtains.rods, "L"),

    LAHAUT_KEY("thrust", "per_event", thrust.per_event, "F", kNonNegative)
        .in_panel({"Thrust", "per event", 0.0, 2.0, "%.2f", false,
                   "Force each arrow key press (or key repeat) adds along its axis."}),
    LAHAUT_KEY("thrust", "max", thrust.max, "F", kNonNegative)
        .in_panel({"Thrust", "cap", 0.0, 10.0, "%.2f", false, "Largest motor force per axis (x and z)."}),

    LAHAUT_KEY("ground", "height", ground.height, "L"),
    LAHAUT_KEY("ground", "friction", ground.friction, "-", kNonNegative)
        .in_panel({"House", "ground friction", 0.0, 2.0, "%.2f", false,
                   "Coulomb friction of the house on the ground: more, it slides less when the\n"
                   "motor or the wind pushes it along the lawn."}),
    LAHAUT_KEY("ground", "size", ground.size, "L", kPositive),

    LAHAUT_KEY("birds", "count", birds.count, "-", closed(0, 100000)),

    LAHAUT_KEY("meshes", "house", meshes.house, "-"),
    LAHAUT_KEY("meshes", "balloon", meshes.balloon, "-"),
    LAHAUT_KEY("meshes", "bird_up", meshes.bird_up, "-"),
    LAHAUT_KEY("meshes", "bird_down", meshes.bird_down, "-"),
};

#undef LAHAUT_KEY

std::string range_number(double v) { return format_double(v); }

template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}
// NaN == NaN here, so that a spec always equals itself.
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same(const Vec3& a, const Vec3& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}
bool same(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

}  // namespace

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && !has_hi) return std::string(lo_open ? "> " : ">= ") + range_number(lo);
  if (!has_lo && has_hi) return std::string(hi_open ? "< " : "<= ") + range_number(hi);
  if (!has_lo && !has_hi) return "finite";
  return std::string("in ") + (lo_open ? "(" : "[") + range_number(lo) + ", " + range_number(hi) +
         (hi_open ? ")" : "]");
}

Kind Key::kind() const {
  switch (ref.index()) {
    case 0:
      return Kind::Float;
    case 1:
      return Kind::Int;
    case 2:
      return Kind::Seed;
    case 3:
      return Kind::Bool;
    case 4:
      return Kind::String;
    case 5:
      return Kind::Vec3;
    default:
      return palette ? Kind::Palette : Kind::Vec3List;
  }
}

std::string Key::default_text() const { return value_text(*this, SceneSpec{}); }

void copy_live(const SceneSpec& from, SceneSpec& to) {
  for (const auto& k : kTable) {
    if (!k.live) continue;
    std::visit([&](auto get) { get(to) = get(const_cast<SceneSpec&>(from)); }, k.ref);
  }
}

std::string Key::full_name() const {
  return table.empty() ? std::string(name) : std::string(table) + "." + std::string(name);
}

std::string_view Key::type_name() const {
  switch (kind()) {
    case Kind::Float:
      return "float";
    case Kind::Int:
      return "integer";
    case Kind::Seed:
      return "integer";
    case Kind::Bool:
      return "boolean";
    case Kind::String:
      return "string";
    case Kind::Vec3:
      return "[x, y, z]";
    case Kind::Vec3List:
      return "array of [x, y, z]";
    case Kind::Palette:
      return "array of colours";
  }
  return "?";
}

const std::vector<Key>& table() { return kTable; }

const std::vector<std::string_view>& table_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const auto& k : kTable)
      if (!k.table.empty() && (out.empty() || out.back() != k.table)) out.push_back(k.table);
    return out;
  }();
  return names;
}

const Key* find(std::string_view table_name, std::string_view name) {
  for (const auto& k : kTable)
    if (k.table == table_name && k.name == name) return &k;
  return nullptr;
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, end);
}

}  // namespace lahaut::scene_keys

namespace lahaut {

bool scene_equal(const SceneSpec& a, const SceneSpec& b, std::string* first_difference) {
  for (const auto& key : scene_keys::table()) {
    const bool eq = key.visit_pair(
        a, b, [](const auto& va, const auto& vb) { return scene_keys::same(va, vb); });
    if (!eq) {
      if (first_difference) *first_difference = key.full_name();
      return false;
    }
  }
  return true;
}

}  // namespace lahaut
