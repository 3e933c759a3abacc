// What CustomBackend tells the outside: statistics and divergence after a step, the snapshot
// the renderer reads, and the state hash.
#include <cmath>
#include <cstdio>

#include "custom/custom_backend.hpp"
#include "divergence.hpp"
#include "state_hash.hpp"

namespace lahaut {
namespace {

inline double norm2(const Vec3& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }
inline bool finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
// Nothing non-finite goes to readers: a diverged part is drawn at the origin instead.
// (A finite double beyond the float range would still become inf: checked after the cast.)
inline glm::vec3 out(const Vec3& a) {
  const glm::vec3 f(a);
  return std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z) ? f : glm::vec3(0.0f);
}

// Rotates +y onto the unit vector u: half-way quaternion (1 + y.u, y x u), normalised.
glm::quat up_to(const Vec3& u) {
  if (!finite(u)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const double w = 1.0 + u.y;
  if (w < 1e-9) return glm::quat(0.0f, 1.0f, 0.0f, 0.0f);  // u = -y: half a turn about x
  const double x = u.z, z = -u.x;
  const double l = std::sqrt(w * w + x * x + z * z);
  return glm::quat(static_cast<float>(w / l), static_cast<float>(x / l), 0.0f,
                   static_cast<float>(z / l));
}

// "" when (p, v) is sound, else why not.
const char* unsound(const Vec3& p, const Vec3& v, double max_speed, double max_distance) {
  if (!finite(p)) return "non-finite position";
  if (!finite(v)) return "non-finite velocity";
  if (norm2(v) > max_speed * max_speed) return "speed beyond the divergence bound";
  if (norm2(p) > max_distance * max_distance) return "position beyond the divergence bound";
  return "";
}

}  // namespace

// "balloon 3: why at step 40 (t = 0.667 s); strings.stiffness = ..." (index < 0: no index).
std::string CustomBackend::divergence_report(const char* part, int index, const char* why) const {
  char buf[320];
  if (index >= 0)
    std::snprintf(buf, sizeof buf, "%s %d: %s at step %lld (t = %.3f s); ", part, index, why,
                  static_cast<long long>(steps_), time_);
  else
    std::snprintf(buf, sizeof buf, "%s: %s at step %lld (t = %.3f s); ", part, why,
                  static_cast<long long>(steps_), time_);
  const double dt = last_dt_ > 0.0 ? last_dt_ : spec_.dt;
  return buf + divergence_parameters(spec_, dt, substeps(dt), part);
}

std::string CustomBackend::find_overstretched() const {
  for (int i = 0; i < balloons_.size(); ++i) {
    if (!balloons_.attached[i]) continue;
    const Vec3 d = balloons_.knot(i) - balloons_.anchor_world(i, house_.p);
    const double stretch = std::sqrt(norm2(d)) / balloons_.length[i] - 1.0;
    if (stretch > kMaxStretch) {
      char why[96];
      std::snprintf(why, sizeof why, "stretched to %.3g times its length", stretch + 1.0);
      return divergence_report("string", i, why);
    }
  }
  return {};
}

std::string CustomBackend::find_divergence() const {
  const char* why = unsound(house_.p, house_.v, kMaxSpeed, kMaxDistance);
  if (*why) return divergence_report("house", -1, why);
  for (int i = 0; i < balloons_.size(); ++i)
    if (*(why = unsound(balloons_.p[i], balloons_.v[i], kMaxSpeed, kMaxDistance)))
      return divergence_report("balloon", i, why);
  const int n = strings_.particles();
  for (int s = 0; s < strings_.size(); ++s)
    for (int k = 0; k < n; ++k)
      if (*(why =
                unsound(strings_.points(s)[k], strings_.velocities(s)[k], kMaxSpeed, kMaxDistance)))
        return divergence_report("string", s, why);
  const int per = curtains_.per_curtain();
  for (int c = 0; c < curtains_.count(); ++c)
    for (int k = 0; k < per; ++k) {
      const size_t i = static_cast<size_t>(c) * per + k;
      if (*(why = unsound(curtains_.x[i], curtains_.v[i], kMaxSpeed, kMaxDistance)))
        return divergence_report("curtain", c, why);
    }
  return {};
}

void CustomBackend::measure(double step_ms) {
  StepStats& st = stats_;
  st.step_ms = step_ms;
  const int nb = balloons_.size();
  st.balloons_attached = balloons_.attached_count();
  st.balloons_free = nb - st.balloons_attached;
  st.strings_awake = strings_.awake_count();

  // The balloons from the solver's slots (the same state as balloons_ after the step).
  const custom::BalloonMeasure bm =
      solver_.measure(house_.p, spec_.balloons.mass, kMaxSpeed, kMaxDistance);
  st.max_string_stretch = bm.max_string_stretch;
  st.max_penetration = bm.contacts.max_penetration;
  st.max_penetration_ratio = bm.contacts.max_penetration_ratio;
  st.contacts = bm.contacts.contacts;
  st.max_string_penetration = string_penetration();

  // Kinetic energy and soundness in one pass over what moves; the slow search that names the
  // culprit runs only when something is wrong. Sums carry a NaN along where max() drops it.
  double ke = spec_.house.fixed ? 0.0 : 0.5 * spec_.house.mass * norm2(house_.v);
  ke += bm.kinetic_energy;
  bool sound = bm.sound && finite(house_.p) && finite(house_.v) &&
               norm2(house_.v) <= kMaxSpeed * kMaxSpeed && norm2(house_.p) <= kMaxDistance * kMaxDistance;
  double v2_sum = 0.0, v2_max = 0.0, p2_sum = 0.0, p2_max = 0.0;
  auto visit = [&](const Vec3& p, const Vec3& v) {
    const double v2 = norm2(v), p2 = norm2(p);
    v2_sum += v2, p2_sum += p2;
    v2_max = std::max(v2_max, v2), p2_max = std::max(p2_max, p2);
  };
  // The strings' figures were taken while they stepped.
  const custom::StringSet::Figures sf = strings_.figures();
  const int n = strings_.particles();
  const double ms = spec_.strings.particle_mass;
  ke += 0.5 * ms * sf.awake_v2;
  ke += 0.5 * ms * n * norm2(house_.v) * sf.asleep;  // collapsed: its particles ride with the anchor
  v2_sum += sf.v2_sum, p2_sum += sf.x2_sum;
  v2_max = std::max(v2_max, sf.v2_max), p2_max = std::max(p2_max, sf.x2_max);
  const double before = v2_sum;
  for (size_t k = 0; k < curtains_.x.size(); ++k) visit(curtains_.x[k], curtains_.v[k]);
  ke += 0.5 * curtains_.particle_mass() * (v2_sum - before);
  st.kinetic_energy = ke;
  sound = sound && std::isfinite(v2_sum) && std::isfinite(p2_sum) && v2_max <= kMaxSpeed * kMaxSpeed &&
          p2_max <= kMaxDistance * kMaxDistance;

  if (!sound || !std::isfinite(ke)) {
    std::string why = find_divergence();
    if (why.empty()) why = divergence_report("world", -1, "kinetic energy non-finite");
    st.diverged = true;
    st.divergence = std::move(why);
  } else if (st.max_string_stretch > kMaxStretch) {
    std::string why = find_overstretched();
    if (why.empty()) why = divergence_report("string", -1, "stretched beyond the divergence bound");
    st.diverged = true;
    st.divergence = std::move(why);
  } else if (!watch_finding_.empty()) {  // garbage while finite, found by watch() earlier
    st.diverged = true;
    st.divergence = watch_finding_;
  }
}

void CustomBackend::snapshot(WorldSnapshot& o) const {
  o.clear();
  o.time = time_;
  o.house_position = out(house_.p);
  o.house_velocity = out(house_.v);
  o.house_size = out(spec_.house.size);
  o.thrust = out(thrust_);

  // Sized first, then written in place: the balloons in two halves, the strings from their
  // offsets (an awake string's points, a sleeping one's two ends), on two threads when the
  // solver has them.
  const int nb = balloons_.size();
  o.balloons.resize(nb);
  const int n = strings_.particles(), ns = strings_.size();
  o.string_offsets.resize(static_cast<size_t>(ns) + 1);
  uint32_t total = 0;
  for (int s = 0; s < ns; ++s) o.string_offsets[s + 1] = total += strings_.awake[s] ? n : 2;
  o.string_points.resize(total);
  auto fill = [&](int half) {
    for (int i = half ? nb / 2 : 0, end = half ? nb : nb / 2; i < end; ++i) {
      BalloonView& b = o.balloons[i];
      b.position = out(balloons_.p[i]);
      b.orientation = up_to(balloons_.u[i]);
      b.radius = static_cast<float>(balloons_.radius[i]);
      b.small_radius = static_cast<float>(balloons_.small_radius[i]);
      b.offset = static_cast<float>(balloons_.offset[i]);
      b.color = out(balloons_.color[i]);
      b.attached = balloons_.attached[i] != 0;
      b.velocity = out(balloons_.v[i]);
    }
    for (int s = half ? ns / 2 : 0, end = half ? ns : ns / 2; s < end; ++s) {
      const Vec3* p = strings_.points(s);
      glm::vec3* w = o.string_points.data() + o.string_offsets[s];
      if (strings_.awake[s]) {
        for (int k = 0; k < n; ++k) w[k] = out(p[k]);
      } else {
        w[0] = out(p[0]), w[1] = out(p[n - 1]);
      }
    }
  };
  if (parallel_)
    worker_->both([&] { fill(0); }, [&] { fill(1); });
  else
    fill(0), fill(1);

  o.curtains.resize(curtains_.count());
  for (int c = 0; c < curtains_.count(); ++c) {
    CurtainView& cv = o.curtains[c];
    cv.rows = curtains_.rows();
    cv.cols = curtains_.cols();
    cv.points.clear();
    const Vec3* p = curtains_.points(c);
    for (int k = 0; k < curtains_.per_curtain(); ++k) cv.points.push_back(out(p[k]));
  }
}

uint64_t CustomBackend::state_hash() const {
  StateHasher h;
  h.add(time_);
  h.add(steps_);
  h.add(house_.p), h.add(house_.v);
  const int nb = balloons_.size();
  h.add(nb);
  for (int i = 0; i < nb; ++i) {
    h.add(balloons_.p[i]), h.add(balloons_.v[i]);
    h.add(balloons_.attached[i]), h.add(balloons_.free_age[i]);
  }
  const int n = strings_.particles();
  h.add(strings_.size());
  for (int s = 0; s < strings_.size(); ++s) {
    h.add(strings_.awake[s]), h.add(strings_.free_end[s]), h.add(strings_.awake_time[s]);
    const Vec3* p = strings_.points(s);
    const Vec3* v = strings_.velocities(s);
    if (strings_.awake[s]) {
      h.add_bytes(p, sizeof(Vec3) * n);
      h.add_bytes(v, sizeof(Vec3) * n);
    } else {
      h.add(p[0]), h.add(p[n - 1]);
    }
  }
  h.add(curtains_.count());
  h.add_bytes(curtains_.x.data(), sizeof(Vec3) * curtains_.x.size());
  h.add_bytes(curtains_.v.data(), sizeof(Vec3) * curtains_.v.size());
  return h.value();
}

}  // namespace lahaut
