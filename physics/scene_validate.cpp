// validate_scene: every value of a SceneSpec checked for sense, and a rough memory estimate so
// that a typo of a few zeros is refused with a message instead of an out-of-memory kill.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "scene_keys.hpp"
#include "scene_toml.hpp"

namespace lahaut {

namespace {

using scene_keys::format_double;

// What a built scene holds while it steps, per item, calibrated on measured resident memory
// (peak VmRSS of `lahaut step --scene up --balloons N --seconds 0.2`, release build, 2026-12; the
// slope between N = 4,000 and 16,000, so the process's own ~13 MiB is not counted):
//   custom: 2.2 KiB a balloon with 10 string particles (film 1.5, liftoff 1.7): the solver's
//     slots, the balloon set, the strings' arrays, the contact and pair lists (a packing gives a
//     sphere a dozen or so neighbours: the lists are bounded by the geometry once the layout
//     starts overlap-free, and a run whose overlaps stay deep is stopped as diverged), the
//     spatial hash, the snapshot;
//   bullet: 25 KiB a balloon (film 21): the rigid body, its compound and two sphere shapes, the
//     broad-phase proxy and pair cache, a dozen persistent manifolds shared by two, the soft-body
//     rope (its nodes, links and anchor) and the world's arrays.
// The per-particle parts are what a string of more particles adds (Bullet's soft-body node and
// link are a few hundred bytes). kEstimateMargin covers denser canopies and allocator slack.
constexpr double kCustomBytesPerBalloon = 1600.0;
constexpr double kCustomBytesPerStringParticle = 64.0;  // position + velocity (48) + snapshot point
constexpr double kBulletBytesPerBalloon = 19000.0;
constexpr double kBulletBytesPerStringParticle = 640.0;
constexpr double kBytesPerCurtainParticle = 256.0;  // state, ~6 springs, snapshot point (each backend)
constexpr double kEstimateMargin = 1.25;
constexpr double kMemoryCap = 16.0 * 1024 * 1024 * 1024;

std::string vec_text(const Vec3& v) {
  std::string out = "[";
  out += format_double(v.x);
  out += ", ";
  out += format_double(v.y);
  out += ", ";
  out += format_double(v.z);
  return out += "]";
}


[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw SceneError(where + ": " + what);
}

// A float (the animation layer's) is shown as the float it is ("-0.2", not -0.200000003).
template <class T>
void check_number(const std::string& where, const std::string& name, T value,
                  const scene_keys::Range& r) {
  const double v = static_cast<double>(value);
  const auto text = [&] {
    if constexpr (std::is_same_v<T, float>) return scene_keys::format_float(value);
    else return format_double(v);
  };
  if (!std::isfinite(v)) fail(where, "'" + name + "' must be finite, got " + text());
  if (!r.contains(v)) fail(where, "'" + name + "' must be " + r.describe() + ", got " + text());
}

void check_key(const scene_keys::Key& key, const SceneSpec& spec, const std::string& where) {
  const std::string name = key.full_name();
  key.visit(spec, [&](const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, float>) {
      if constexpr (std::is_same_v<T, int>)
        check_number(where, name, static_cast<double>(value), key.range);
      else
        check_number(where, name, value, key.range);
    } else if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, glm::vec3>) {
      for (int i = 0; i < 3; ++i)
        check_number(where, name + "[" + std::to_string(i) + "]", value[i], key.range);
    } else if constexpr (std::is_same_v<T, std::vector<Vec3>>) {
      if (key.palette && value.empty())
        fail(where, "'" + name + "' must hold at least one colour, got []");
      for (size_t i = 0; i < value.size(); ++i) {
        const Vec3& c = value[i];
        const std::string item = name + "[" + std::to_string(i) + "]";
        for (int j = 0; j < 3; ++j) {
          if (!std::isfinite(c[j]))
            fail(where, "'" + item + "' must be finite, got " + vec_text(c));
          if (!key.range.contains(c[j]))
            fail(where, "'" + item + "' components must be " + key.range.describe() + ", got " +
                            vec_text(c));
        }
      }
    } else if constexpr (std::is_same_v<T, std::vector<Vec2>>) {
      for (size_t i = 0; i < value.size(); ++i) {
        const Vec2& wh = value[i];
        const std::string item = name + "[" + std::to_string(i) + "]";
        std::string text = "[";  // appended (GCC 12 warns on "[" + std::string: -Wrestrict)
        text += format_double(wh.x);
        text += ", ";
        text += format_double(wh.y);
        text += "]";
        for (int j = 0; j < 2; ++j)
          if (!std::isfinite(wh[j]) || !key.range.contains(wh[j]))
            fail(where, "'" + item + "' = " + text + ": width and height must be " +
                            key.range.describe());
      }
    }
  });
}

}  // namespace

double scene_memory_limit_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return kMemoryCap;
  return std::min(kMemoryCap, static_cast<double>(pages) * static_cast<double>(page));
}

std::string bytes_text(double b) {
  static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (b >= 1024.0 && u < 6) {
    b /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, b < 10.0 ? "%.1f %s" : "%.0f %s", b, kUnits[u]);
  return buf;
}

double estimate_scene_bytes(const SceneSpec& s, std::string_view backend) {
  // In doubles: the counts being checked may be absurd, and count + 64 must not overflow.
  const double balloons = std::max(s.balloons.capacity > 0 ? double(s.balloons.capacity) : s.balloons.count + 64.0,
                                   double(s.balloons.count));
  const bool custom = backend != "bullet", bullet = backend != "custom";
  const double particles = std::max(0, s.strings.particles);
  const double per_balloon =
      (custom ? kCustomBytesPerBalloon + particles * kCustomBytesPerStringParticle : 0.0) +
      (bullet ? kBulletBytesPerBalloon + particles * kBulletBytesPerStringParticle : 0.0);
  const double curtain_particles = std::max(0, s.curtains.count) *
                                   std::max(0.0, double(s.curtains.rows)) *
                                   std::max(0.0, double(s.curtains.cols));
  const double backends = (custom ? 1.0 : 0.0) + (bullet ? 1.0 : 0.0);
  return kEstimateMargin * (std::max(0.0, balloons) * per_balloon +
                            backends * curtain_particles * kBytesPerCurtainParticle);
}

void validate_scene(const SceneSpec& spec, const std::string& where) {
  scene_keys::validate(spec, [&](std::string_view) { return where; });
}

void scene_keys::validate(const SceneSpec& s,
                          const std::function<std::string(std::string_view)>& where_of) {
  for (const auto& key : table()) check_key(key, s, where_of(key.full_name()));
  // A check between two keys is reported where a file set either of them ("" is never set).
  const auto where_either = [&](std::string_view a, std::string_view b) {
    std::string w = where_of(a);
    return w != where_of("") ? w : where_of(b);
  };

  const auto& b = s.balloons;
  if (b.scale_max < b.scale_min)
    fail(where_either("balloons.scale_max", "balloons.scale_min"),
         "'balloons.scale_max' must be >= balloons.scale_min (" + format_double(b.scale_min) +
             "), got " + format_double(b.scale_max));
  if (b.capacity != 0 && b.capacity < b.count)
    fail(where_either("balloons.capacity", "balloons.count"),
         "'balloons.capacity' must be 0 (count + 64) or >= balloons.count (" +
             std::to_string(b.count) + "), got " + std::to_string(b.capacity));
  if (s.strings.length_profile != "uniform" && s.strings.length_profile != "ball")
    fail(where_of("strings.length_profile"),
         "'strings.length_profile' must be \"uniform\" or \"ball\", got \"" +
             s.strings.length_profile + "\"");
  if (s.strings.collide != "none" && s.strings.collide != "balloons" && s.strings.collide != "all")
    fail(where_of("strings.collide"), "'strings.collide' must be \"none\", \"balloons\" or \"all\", got \"" +
                                          s.strings.collide + "\"");
  // A string thicker than a balloon's small sphere would push balloons apart by its own width.
  const double smallest = b.radius * b.scale_min * b.small_ratio;
  if (s.strings.radius > smallest)
    fail(where_either("strings.radius", "balloons.radius"),
         "'strings.radius' must be at most the smallest balloon sphere's radius (balloons.radius x "
         "scale_min x small_ratio = " + format_double(smallest) + "), got " + format_double(s.strings.radius));
  if (s.house.lift_model != "tethers" && s.house.lift_model != "seed")
    fail(where_of("house.lift_model"),
         "'house.lift_model' must be \"tethers\" or \"seed\", got \"" + s.house.lift_model + "\"");
  const auto& c = s.curtains;
  if (c.count > 0) {
    if (c.rows < 2)
      fail(where_either("curtains.rows", "curtains.count"),
           "'curtains.rows' must be >= 2 when curtains.count > 0, got " + std::to_string(c.rows));
    if (c.cols < 2)
      fail(where_either("curtains.cols", "curtains.count"),
           "'curtains.cols' must be >= 2 when curtains.count > 0, got " + std::to_string(c.cols));
    if (c.rods.size() < static_cast<size_t>(c.count))
      fail(where_either("curtains.rods", "curtains.count"),
           "'curtains.rods' must give a rod for each of the " + std::to_string(c.count) +
               " curtains (curtains.count), got " + std::to_string(c.rods.size()));
  }
  // One size per rod, or none: a list of another length is a rod added or dropped and forgotten.
  if (!c.sizes.empty() && c.sizes.size() != c.rods.size())
    fail(where_either("curtains.sizes", "curtains.rods"),
         "'curtains.sizes' must give one [w, h] per rod (" + std::to_string(c.rods.size()) +
             " in curtains.rods) or be [], got " + std::to_string(c.sizes.size()));
  // A house mesh's collider (app/sim/house_mesh_fit.cpp): a solid needs four points.
  if (!s.house.hull.empty() && (s.house.hull.size() < 4 || s.house.hull.size() > 64))
    fail(where_of("house.hull"), "'house.hull' must hold 4 to 64 points (or none: the box of house.size), got " +
                                     std::to_string(s.house.hull.size()));

  const double need = estimate_scene_bytes(s), limit = scene_memory_limit_bytes();
  if (need > limit) {
    const double balloon_part =
        need - 2.0 * kEstimateMargin * std::max(0, c.count) * double(c.rows) * double(c.cols) * kBytesPerCurtainParticle;
    std::string key;
    long long value;
    if (balloon_part >= need / 2) {
      const bool by_capacity = b.capacity > b.count;
      key = by_capacity ? "balloons.capacity" : "balloons.count";
      value = by_capacity ? b.capacity : b.count;
      if (s.strings.particles > value) key = "strings.particles", value = s.strings.particles;
    } else {
      key = "curtains.count", value = c.count;
      if (c.rows > value) key = "curtains.rows", value = c.rows;
      if (c.cols > value) key = "curtains.cols", value = c.cols;
    }
    const bool capped = limit >= kMemoryCap;
    fail(where_of(key), key + " = " + std::to_string(value) + " needs about " + bytes_text(need) +
                            ", more than the " + bytes_text(limit) +
                            (capped ? " a scene may use" : " this machine has"));
  }
}

}  // namespace lahaut
