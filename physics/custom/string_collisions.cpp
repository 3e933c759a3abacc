// CustomBackend's string collisions (strings.collide) and their measure (max_string_penetration).
//
// Once per step, after the strings' backward-Euler step: the balloons' spheres go into a dense
// grid (string_capsules.hpp), every awake string's segments are pushed out of the spheres of the
// other balloons (position projection, kSweeps Gauss-Seidel sweeps, the pinned ends fixed) and
// out of the house box, then lose their velocity into what they touch; the momentum that takes,
// at the string's physical mass (strings.mass spread over its particles: the drawn particles'
// particle_mass weighs nothing on the balloons, see scene_spec.hpp), goes to the balloon, which
// takes it at its next step. Weightless strings (mass 0, the seed's) push nothing back.
//
// Sleeping strings (collapsed to their two ends) are their chord: one whose chord a balloon
// entered wakes (straight between its ends, as it would on any disturbance) and is pushed like an
// awake one; a string that touched something restarts its sleep clock, so a string draped over a
// balloon never falls asleep straight through it.
//
// "all" adds string against string: pairs of awake strings whose bounding boxes overlap, pushed
// apart segment by segment. The strings of a canopy all meet at the chimney, so the pairs near
// the anchors are many; the docs (docs/strings.md) give the cost.
#include <algorithm>
#include <cmath>

#include "custom/custom_backend.hpp"

namespace lahaut {
namespace {

constexpr int kSweeps = 4;

inline double norm2(const Vec3& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }

}  // namespace

void CustomBackend::index_spheres() {
  const int nb = balloons_.size();
  capsule_spheres_.clear();
  capsule_spheres_.reserve(2 * static_cast<size_t>(nb));
  for (int i = 0; i < nb; ++i) {
    capsule_spheres_.push_back({balloons_.p[i], balloons_.radius[i], i, balloons_.v[i]});
    capsule_spheres_.push_back({balloons_.small_centre(i), balloons_.small_radius[i], i, balloons_.v[i]});
  }
  capsules_.build(capsule_spheres_, spec_.strings.radius);
}

double CustomBackend::string_penetration() {
  if (!string_measure_.begin(string_capsules::collide_of(spec_.strings), steps_, strings_.size()))
    return string_measure_.end();
  index_spheres();
  const double r = spec_.strings.radius;
  const int n = strings_.particles();
  // Two halves of the strings, on two threads when the solver has them (a maximum: the same
  // figure either way).
  double deepest[2] = {0.0, 0.0};
  auto run = [&](int half, int lo, int hi) {
    for (int s = lo; s < hi; ++s) {
      if (!string_measure_.due(s)) continue;
      const Vec3* px = strings_.points(s);
      const Vec3 chord[2] = {px[0], px[n - 1]};
      const double d = strings_.awake[s] ? string_capsules::polyline_penetration(capsules_, px, n, s, r)
                                         : string_capsules::polyline_penetration(capsules_, chord, 2, s, r);
      deepest[half] = std::max(deepest[half], d);
    }
  };
  const int ns = strings_.size(), mid = ns / 2;
  if (parallel_)
    worker_->both([&] { run(0, 0, mid); }, [&] { run(1, mid, ns); });
  else
    run(0, 0, mid), run(1, mid, ns);
  string_measure_.add(std::max(deepest[0], deepest[1]));
  return string_measure_.end();
}

void CustomBackend::collide_strings() {
  const string_capsules::Collide mode = string_capsules::collide_of(spec_.strings);
  if (mode == string_capsules::Collide::kNone || strings_.size() == 0) return;
  index_spheres();
  const double r = spec_.strings.radius;
  const int n = strings_.particles();
  const int nb = balloons_.size();
  const double particle_mass = spec_.strings.mass / n;
  string_reaction_.assign(nb, Vec3{0.0});
  inv_mass_.assign(n, 1.0);
  bool moved = false;
  for (int s = 0; s < strings_.size(); ++s) {
    Vec3* px = strings_.points(s);
    if (!strings_.awake[s]) {
      const Vec3 chord[2] = {px[0], px[n - 1]};
      if (string_capsules::polyline_penetration(capsules_, chord, 2, s, r) <= 0.0) continue;
      strings_.wake(s, house_.v, balloons_.v[s]);
    }
    Vec3* pv = strings_.v.data() + static_cast<size_t>(s) * n;
    // The knot is the balloon's and the anchor the house's (unless released): never moved here.
    inv_mass_[0] = strings_.free_end[s] ? 1.0 : 0.0;
    inv_mass_[n - 1] = 0.0;
    const string_capsules::PushResult pr = string_capsules::push_polyline(
        capsules_, px, pv, inv_mass_.data(), n, s, r, kSweeps, particle_mass, string_reaction_);
    const int boxed = string_capsules::push_out_of_box(px, pv, inv_mass_.data(), n, house_.p,
                                                       spec_.house.size, house_.v, r);
    if (pr.contacts > 0 || boxed > 0) {
      strings_.awake_time[s] = 0.0;  // in contact: stays awake
      moved = true;
    }
  }
  if (mode == string_capsules::Collide::kAll) {
    // Awake strings' boxes, then every pair whose boxes (inflated by 2r) overlap.
    struct Box {
      Vec3 lo, hi;
      int s;
    };
    std::vector<Box> boxes;
    for (int s = 0; s < strings_.size(); ++s) {
      if (!strings_.awake[s]) continue;
      const Vec3* px = strings_.points(s);
      Box b{px[0], px[0], s};
      for (int k = 1; k < n; ++k) b.lo = glm::min(b.lo, px[k]), b.hi = glm::max(b.hi, px[k]);
      b.lo -= Vec3{r}, b.hi += Vec3{r};
      boxes.push_back(b);
    }
    std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
      return a.lo.x < b.lo.x || (a.lo.x == b.lo.x && a.s < b.s);
    });
    std::vector<double> wb(n, 1.0);
    for (size_t i = 0; i < boxes.size(); ++i)
      for (size_t j = i + 1; j < boxes.size() && boxes[j].lo.x <= boxes[i].hi.x; ++j) {
        const Box &a = boxes[i], &b = boxes[j];
        if (a.hi.y < b.lo.y || b.hi.y < a.lo.y || a.hi.z < b.lo.z || b.hi.z < a.lo.z) continue;
        inv_mass_[0] = strings_.free_end[a.s] ? 1.0 : 0.0, inv_mass_[n - 1] = 0.0;
        wb[0] = strings_.free_end[b.s] ? 1.0 : 0.0, wb[n - 1] = 0.0;
        if (string_capsules::push_polylines_apart(strings_.points(a.s), inv_mass_.data(), n,
                                                  strings_.points(b.s), wb.data(), n, r) > 0) {
          strings_.awake_time[a.s] = strings_.awake_time[b.s] = 0.0;
          moved = true;
        }
      }
  }
  if (moved) strings_.moved();
  // The reaction: the balloons take the momentum the strings took from them.
  const double mass = spec_.balloons.mass;
  if (spec_.strings.mass > 0.0 && mass > 0.0)
    for (int i = 0; i < nb; ++i)
      if (norm2(string_reaction_[i]) > 0.0) balloons_.v[i] += string_reaction_[i] / mass;
}

}  // namespace lahaut
