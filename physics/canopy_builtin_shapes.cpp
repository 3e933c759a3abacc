// The built-in canopy shapes' construction (canopy_builtin_shapes.hpp). The formulas and their
// order of operations are those of the script that first made assets/meshes/canopy/ (removed
// once they moved here), so the OBJs kept their vertex and face lines byte for byte: std::pow
// where it wrote x ** n, sums left to right, and this file built without contracting a * b + c
// into one rounding (physics/CMakeLists.txt).
#include "canopy_builtin_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <utility>

#include "scene_error.hpp"

namespace lahaut::canopy_shapes {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 normalise(const Vec3& v) {
  const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / n, v.y / n, v.z / n};
}

ShapeMesh icosphere(int levels) {
  const double t = (1.0 + std::pow(5.0, 0.5)) / 2.0;
  ShapeMesh m;
  for (const Vec3& v : {Vec3{-1, t, 0}, Vec3{1, t, 0}, Vec3{-1, -t, 0}, Vec3{1, -t, 0}, Vec3{0, -1, t}, Vec3{0, 1, t},
                        Vec3{0, -1, -t}, Vec3{0, 1, -t}, Vec3{t, 0, -1}, Vec3{t, 0, 1}, Vec3{-t, 0, -1}, Vec3{-t, 0, 1}})
    m.vertices.push_back(normalise(v));
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> mids;
    auto mid = [&](int a, int b) {
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      const auto it = mids.find(key);
      if (it != mids.end()) return it->second;
      const Vec3 va = m.vertices[a], vb = m.vertices[b];
      m.vertices.push_back(normalise({(va.x + vb.x) / 2, (va.y + vb.y) / 2, (va.z + vb.z) / 2}));
      const int i = static_cast<int>(m.vertices.size()) - 1;
      mids.emplace(key, i);
      return i;
    };
    std::vector<std::array<int, 3>> out;
    out.reserve(4 * m.faces.size());
    for (const auto& [a, b, c] : m.faces) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);  // in this order: it numbers them
      out.push_back({a, ab, ca});
      out.push_back({b, bc, ab});
      out.push_back({c, ca, bc});
      out.push_back({ab, bc, ca});
    }
    m.faces = std::move(out);
  }
  return m;
}

using Radius = std::function<double(const Vec3&)>;

// The icosphere with each unit direction d moved to radius(d) d.
ShapeMesh radial(const std::string& title, const Radius& radius) {
  ShapeMesh m = icosphere(4);
  m.title = title;
  for (Vec3& d : m.vertices) {
    const double r = radius(d);
    d = Vec3{r * d.x, r * d.y, r * d.z};
  }
  return m;
}

Radius ellipsoid_radius(double a, double b, double c) {
  return [=](const Vec3& d) {
    return 1.0 / std::sqrt(std::pow(d.x / a, 2) + std::pow(d.y / b, 2) + std::pow(d.z / c, 2));
  };
}

// y is the heart's up (the formula's z), z its depth (the formula's y).
double heart_radius(const Vec3& d) {
  auto f = [&](double r) {
    const double x = r * d.x, y = r * d.y, z = r * d.z;
    return std::pow(x * x + 2.25 * z * z + y * y - 1.0, 3) - x * x * std::pow(y, 3) -
           0.1125 * z * z * std::pow(y, 3);
  };
  double lo = 0.0, hi = 0.01;
  while (f(hi) < 0.0) lo = hi, hi = hi + 0.01;  // the first crossing outward (f < 0 inside)
  for (int i = 0; i < 50; ++i) {
    const double m = 0.5 * (lo + hi);
    if (f(m) < 0.0)
      lo = m;
    else
      hi = m;
  }
  return 0.5 * (lo + hi);
}

// The cloud's nine lumps: a direction on its top or sides (azimuth uniform, elevation uniform in
// [-0.15, 1] radians), a height (a share of the radius, in [0.06, 0.14]) and an angular width (in
// [0.35, 0.6] radians). Drawn once with a seeded generator (Python's random.Random(14)) and kept
// as numbers, so the cloud is the same wherever it is built.
struct Lump {
  Vec3 dir;
  double amp, width;
};
constexpr Lump kLumps[9] = {
    {{0.6195840856638706, 0.6115145582285826, 0.49210314555646484}, 0.11216336162514204, 0.5850880973915294},
    {{-0.13091019565952774, 0.14364322266502005, 0.9809327934444805}, 0.11872474913157574, 0.514612504560019},
    {{-0.26274820002949095, 0.5946804307028664, 0.7598148252833161}, 0.09173389160264112, 0.5443791469725281},
    {{0.7316263155903227, 0.10655336885018948, 0.6733270482628817}, 0.1321170469019759, 0.43950816990407326},
    {{-0.04666465959523641, 0.6996614035019401, 0.7129490374455639}, 0.11053311378733438, 0.3874258890022533},
    {{-0.7754230011988673, 0.575813583940315, -0.259148385604756}, 0.07319585979616958, 0.5129245729556993},
    {{0.6957059814700098, 0.2353961577211434, 0.6786617981564698}, 0.066656640335354, 0.4011054244899732},
    {{0.9419636236708467, 0.3090815736624043, -0.13104622277371922}, 0.13923461075681798, 0.45966201293545106},
    {{-0.5129440260501195, 0.7535756753068654, -0.41111084603218184}, 0.11495068006882364, 0.377882863914185},
};

double cloud_radius(const Vec3& d) {
  static const Radius base = ellipsoid_radius(1.0, 0.62, 0.8);
  double r = base(d), bump = 0.0;
  for (const Lump& l : kLumps) {
    const double cosang = std::max(-1.0, std::min(1.0, d.x * l.dir.x + d.y * l.dir.y + d.z * l.dir.z));
    bump += l.amp * std::exp(-std::pow(std::acos(cosang) / l.width, 2));
  }
  if (d.y < 0.0) r *= 1.0 - 0.18 * std::pow(-d.y, 2);  // flatter underneath: a cloud's base
  return r * (1.0 + bump);
}

ShapeMesh box() {
  ShapeMesh m;
  m.title = "a box 1.4 x 0.9 x 1.0";
  const double hx = 0.7, hy = 0.45, hz = 0.5;
  // Corner index = 4 (x > 0) + 2 (y > 0) + (z > 0); each quad wound outward.
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
      for (const double sz : {-1.0, 1.0}) m.vertices.push_back({sx * hx, sy * hy, sz * hz});
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads) {
    m.faces.push_back({q[0], q[1], q[2]});
    m.faces.push_back({q[0], q[2], q[3]});
  }
  return m;
}

}  // namespace

const std::vector<std::string>& names() {
  static const std::vector<std::string> kNames = {"box", "cloud", "ellipsoid", "heart"};
  return kNames;
}

std::string names_text() {
  std::string out;
  for (const std::string& n : names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool is_builtin(const std::string& shape) {
  return std::find(names().begin(), names().end(), shape) != names().end();
}

ShapeMesh mesh(const std::string& name) {
  if (name == "ellipsoid") return radial("an ellipsoid 2.6 x 1.6 x 2.0", ellipsoid_radius(1.3, 0.8, 1.0));
  if (name == "box") return box();
  if (name == "heart") return radial("a heart, point down", heart_radius);
  if (name == "cloud") return radial("the film's canopy: a rounded, slightly irregular cloud", cloud_radius);
  throw SceneError("canopy.shape " + name + ": not a built-in shape (" + names_text() +
                   ") and, without a file extension, not a mesh file");
}

std::vector<Vec3> triangles(const std::string& name) {
  const ShapeMesh m = mesh(name);
  std::vector<Vec3> out;
  out.reserve(3 * m.faces.size());
  for (const auto& f : m.faces)
    for (const int i : f) out.push_back(m.vertices[i]);
  return out;
}

std::string obj_text(const std::string& name) {
  const ShapeMesh m = mesh(name);
  std::string out = "# " + name + ": " + m.title + " (lahaut canopy-shape " + name +
                    "; a canopy shape, docs/canopy.md)\n";
  char line[128];
  for (const Vec3& v : m.vertices) {
    std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", v.x, v.y, v.z);
    out += line;
  }
  for (const auto& f : m.faces) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", f[0] + 1, f[1] + 1, f[2] + 1);
    out += line;
  }
  return out;
}

}  // namespace lahaut::canopy_shapes
