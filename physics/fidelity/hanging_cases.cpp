// The fidelity cases of things that hang still: a string between two pinned ends at one height
// (its own model's closed form on each backend: the custom solver's zero-rest-length spring chain
// hangs as a parabola whatever its length, Bullet's chain of links of fixed length as a discrete
// catenary), and a curtain hanging from its rod (each vertical spring stretched by the weight
// below it over its stiffness).
#include <algorithm>
#include <cmath>
#include <vector>

#include "fidelity/fidelity_cases.hpp"
#include "fidelity/fidelity_support.hpp"

namespace lahaut::fidelity {

namespace {

bool bullet(std::string_view backend) { return backend.substr(0, 6) == "bullet"; }

// A chain of `links` links of length `seg`, its ends pinned `chord` apart at one height, a weight
// w on each interior node: node k's drop below the chord and its distance along it. Each interior
// node balances H (s_k - s_{k-1}) = w, so the slopes are s_j = (w / H) (j - (links - 1) / 2),
// and H is the one for which the links span the chord (found by bisection on w / H).
std::vector<Vec3> discrete_catenary(int links, double seg, double chord) {
  auto slope = [&](double q, int j) { return q * (j - 0.5 * (links - 1)); };
  auto span = [&](double q) {
    double x = 0.0;
    for (int j = 0; j < links; ++j) x += seg / std::sqrt(1.0 + slope(q, j) * slope(q, j));
    return x;
  };
  double lo = 0.0, hi = 1.0;
  while (span(hi) > chord) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (span(mid) > chord ? lo : hi) = mid;
  }
  const double q = 0.5 * (lo + hi);
  std::vector<Vec3> out(links + 1, Vec3{0.0});  // (along, drop, 0)
  for (int j = 0; j < links; ++j) {
    const double c = 1.0 / std::sqrt(1.0 + slope(q, j) * slope(q, j));
    out[j + 1] = out[j] + Vec3{seg * c, -seg * slope(q, j) * c, 0.0};  // drops positive
  }
  return out;
}

}  // namespace

Result string_sag(std::string_view backend) {
  SceneSpec s = one_balloon();
  const double g = std::abs(s.gravity.y);
  s.balloons.buoyancy = s.balloons.mass * g;  // neutral: the balloon stays where it is put
  s.strings.stiffness = 3000.0;  // stiff enough that Bullet's links stretch by under 0.1%
  s.strings.damping = 1.2;       // about critical for the slowest swing on either backend
  s.strings.sleep_speed = 0.0;   // the custom solver's strings never collapse to their ends
  const Tie tie = tie_in(backend, s);
  const double chord = 0.8 * tie.string_length;
  const Vec3 along{1.0, 0.0, 0.0};
  const Vec3 knot = tie.anchor + chord * along;
  std::unique_ptr<Backend> b =
      build_placed(backend, s, knot + Vec3{0.0, tie.knot_below, 0.0}, {0.0, 1.0, 0.0});
  // A thrust on the fixed house moves nothing, but it keeps Bullet from putting the balloon, and
  // with it the rope still settling, to sleep (bullet_sleep.cpp): the custom solver ignores it.
  Controls awake;
  awake.thrust = Vec3{0.0, 0.0, 1e-9};
  for (int i = 0; i < steps_for(s, 20.0); ++i) b->step(s.dt, awake);
  WorldSnapshot snap;
  b->snapshot(snap);

  const int n = std::max(2, s.strings.particles), links = n - 1;
  const uint32_t first = snap.string_offsets.at(0), last = snap.string_offsets.at(1);
  Result r;
  r.diverged = b->stats().diverged || static_cast<int>(last - first) != n;
  if (r.diverged) return r;
  std::vector<Vec3> p(n);
  for (int k = 0; k < n; ++k) p[k] = to_d(snap.string_points[first + k]);
  // Where each particle belongs: the custom solver's balloon turns its axis along the string, so
  // its knot is not quite where it was put; the closed forms take the ends where they are.
  const Vec3 end = p[n - 1] - p[0];
  std::vector<Vec3> expected(n);
  double sag_expected = 0.0;
  if (bullet(backend)) {
    const double span = std::sqrt(end.x * end.x + end.z * end.z);
    const Vec3 h = Vec3{end.x, 0.0, end.z} / span;
    const std::vector<Vec3> c = discrete_catenary(links, tie.string_length / links, span);
    for (int k = 0; k < n; ++k) {
      expected[k] = p[0] + c[k].x * h - Vec3{0.0, c[k].y - end.y * c[k].x / span, 0.0};
      sag_expected = std::max(sag_expected, c[k].y);
    }
  } else {
    const double w = s.strings.particle_mass * g;
    for (int k = 0; k < n; ++k) {
      const double d = w * k * (links - k) / (2.0 * s.strings.stiffness);
      expected[k] = p[0] + end * (static_cast<double>(k) / links) - Vec3{0.0, d, 0.0};
      sag_expected = std::max(sag_expected, d);
    }
  }
  // Each backend against its own string model's closed form (docs/physics.md says why they differ).
  r.quantity = "sag of a string pinned at one height, chord 0.8 of its length, K = 3000";
  r.formula =
      "custom, zero-rest-length springs: the parabola d_k = m g k (N - k) / (2 K); bullet, links "
      "of "
      "fixed length: the discrete catenary, slopes (m g / H)(j - (N - 1) / 2)";
  // The sag: the deepest particle below the chord, straight down.
  const double span2 = end.x * end.x + end.z * end.z;
  double worst = 0.0, sag = 0.0;
  for (int k = 0; k < n; ++k) {
    worst = std::max(worst, glm::length(p[k] - expected[k]));
    const Vec3 q = p[k] - p[0];
    const double t = span2 > 0.0 ? (q.x * end.x + q.z * end.z) / span2 : 0.0;
    sag = std::max(sag, p[0].y + t * end.y - p[k].y);
  }
  r.expected = sag_expected;
  r.value = sag;
  r.error = worst / sag_expected;
  r.note = "the farthest particle from its place in the closed form, over the deepest sag";
  r.bound = bullet(backend) ? 0.02 : 0.001;
  if (bullet(backend))
    r.note +=
        "; the links stretch a little under the tension, which the inextensible form leaves out";
  return r;
}

Result curtain_stretch(std::string_view backend) {
  SceneSpec s = curtain_scene();
  s.air.wind = Vec3{0.0};
  s.curtains.shear_stiffness = 0.0;  // only the structural springs carry the weight
  s.curtains.bend_stiffness = 0.0;
  std::unique_ptr<Backend> b = make_backend(backend);
  b->build(s);
  for (int i = 0; i < steps_for(s, 10.0); ++i) b->step(s.dt, Controls{});
  WorldSnapshot snap;
  b->snapshot(snap);
  const CurtainSpec& c = s.curtains;
  const double rest = c.height / (c.rows - 1), w = c.particle_mass * c.gravity;
  // Spring r (between rows r and r + 1) carries the rows below it.
  auto extension = [&](int row) { return (c.rows - 1 - row) * w / c.stiffness; };
  Result r;
  r.quantity = "stretch of a curtain hanging still (structural springs only)";
  r.formula =
      "each column straight under its pin, spring r's extension (rows - 1 - r) m g / K; the bottom "
      "row's "
      "drop the rest plus their sum";
  r.diverged = b->stats().diverged || snap.curtains.empty();
  if (r.diverged) return r;
  const CurtainView& v = snap.curtains[0];
  double worst = 0.0, drop = 0.0;
  for (int k = 0; k < v.cols; ++k) {
    const Vec3 pin = to_d(v.points[k]);
    for (int row = 0; row + 1 < v.rows; ++row) {
      const Vec3 p = to_d(v.points[(row + 1) * v.cols + k]);
      const Vec3 d = to_d(v.points[row * v.cols + k]) - p;
      worst = std::max(worst, std::abs(glm::length(d) - rest - extension(row)));
      // The rest shape: each column hangs straight down from its pin.
      worst = std::max(worst, std::hypot(p.x - pin.x, p.z - pin.z));
    }
    drop += (v.points[k].y - v.points[(v.rows - 1) * v.cols + k].y) / v.cols;
  }
  r.expected = (c.rows - 1) * rest;
  for (int row = 0; row + 1 < c.rows; ++row) r.expected += extension(row);
  r.value = drop;
  r.error = worst / extension(0);
  r.note =
      "the worst spring's extension error, or particle's distance from the vertical under its pin, "
      "over "
      "the top spring's extension";
  r.bound = 0.01;
  if (bullet(backend)) {
    r.bound = 0.6;
    r.note +=
        "; Bullet's links are position constraints whose stiffness (bullet_materials.hpp) matches "
        "one "
        "spring's correction in a tick between two free particles, not a chain's under a steady "
        "load: the "
        "link to the pinned row stretches 0.82 of the spring's, the others about 1.5 times";
  }
  return r;
}

}  // namespace lahaut::fidelity
