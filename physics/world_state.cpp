// WorldState's helpers: resampling a string to another particle count, the consistency check,
// the bytes in a saved state (field by field, so no padding reaches them) and the jump between two
// states of one world.
#include "world_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace lahaut {

void WorldState::string_of(size_t i, int n, std::vector<Vec3>& x, std::vector<Vec3>& v) const {
  const int m = string_points;
  const Vec3* px = string_x.data() + i * static_cast<size_t>(m);
  const Vec3* pv = string_v.data() + i * static_cast<size_t>(m);
  x.assign(px, px + m);
  v.assign(pv, pv + m);
  if (m == n || m < 2 || n < 2) return;
  std::vector<double> arc(m, 0.0);
  for (int k = 1; k < m; ++k) arc[k] = arc[k - 1] + glm::length(px[k] - px[k - 1]);
  std::vector<Vec3> rx(n), rv(n);
  for (int j = 0; j < n; ++j) {
    const double s = arc[m - 1] * j / (n - 1);
    int k = 0;
    while (k + 2 < m && arc[k + 1] < s) ++k;
    const double seg = arc[k + 1] - arc[k];
    const double t = seg > 1e-12 ? std::clamp((s - arc[k]) / seg, 0.0, 1.0) : 0.0;
    rx[j] = px[k] + (px[k + 1] - px[k]) * t;
    rv[j] = pv[k] + (pv[k + 1] - pv[k]) * t;
  }
  x = std::move(rx);
  v = std::move(rv);
}

bool WorldState::consistent() const {
  const size_t strings = balloons.size() * static_cast<size_t>(std::max(0, string_points));
  const size_t cloth = static_cast<size_t>(std::max(0, curtain_count)) * std::max(0, curtain_rows) *
                       std::max(0, curtain_cols);
  return string_points >= 0 && string_x.size() == strings && string_v.size() == strings &&
         curtain_count >= 0 && curtain_x.size() == cloth && curtain_v.size() == cloth;
}

namespace {

constexpr uint32_t kVersion = 1;

void put_balloon(StateWriter& w, const BalloonState& b) {
  w.put(b.position), w.put(b.velocity), w.put(b.angular_velocity);
  w.put(b.orientation.w), w.put(b.orientation.x), w.put(b.orientation.y), w.put(b.orientation.z);
  w.put<uint8_t>(b.attached), w.put(b.free_age);
  w.put(b.anchor), w.put(b.color);
  w.put(b.radius), w.put(b.small_radius), w.put(b.offset), w.put(b.string_length);
}

BalloonState get_balloon(StateReader& r) {
  BalloonState b;
  r.get(b.position), r.get(b.velocity), r.get(b.angular_velocity);
  r.get(b.orientation.w), r.get(b.orientation.x), r.get(b.orientation.y), r.get(b.orientation.z);
  b.attached = r.get<uint8_t>() != 0;
  r.get(b.free_age);
  r.get(b.anchor), r.get(b.color);
  r.get(b.radius), r.get(b.small_radius), r.get(b.offset), r.get(b.string_length);
  return b;
}

}  // namespace

void put_world_state(StateWriter& w, const WorldState& s) {
  w.tag("WRLD");
  w.put(kVersion);
  w.put(s.time), w.put(s.steps), w.put(s.house_position), w.put(s.house_velocity), w.put(s.thrust);
  w.put<uint64_t>(s.balloons.size());
  for (const BalloonState& b : s.balloons) put_balloon(w, b);
  w.put<int32_t>(s.string_points), w.put(s.string_x), w.put(s.string_v);
  w.put<int32_t>(s.curtain_count), w.put<int32_t>(s.curtain_rows), w.put<int32_t>(s.curtain_cols);
  w.put(s.curtain_x), w.put(s.curtain_v);
  w.put(s.spawn_rng);
}

WorldState get_world_state(StateReader& r) {
  r.expect("WRLD");
  if (r.get<uint32_t>() != kVersion) throw StateError("world state of another version");
  WorldState s;
  r.get(s.time), r.get(s.steps), r.get(s.house_position), r.get(s.house_velocity), r.get(s.thrust);
  const uint64_t n = r.get<uint64_t>();
  if (n > (1u << 24)) throw StateError("state malformed: more balloons than any scene holds");
  s.balloons.reserve(n);
  for (uint64_t i = 0; i < n; ++i) s.balloons.push_back(get_balloon(r));
  s.string_points = r.get<int32_t>();
  r.get(s.string_x), r.get(s.string_v);
  s.curtain_count = r.get<int32_t>(), s.curtain_rows = r.get<int32_t>(), s.curtain_cols = r.get<int32_t>();
  r.get(s.curtain_x), r.get(s.curtain_v);
  r.get(s.spawn_rng);
  if (!s.consistent()) throw StateError("state malformed: the world state's arrays disagree with its counts");
  return s;
}

double StateJump::max() const { return std::max({house, balloons, knots, strings, curtains}); }

StateJump state_jump(const WorldState& a, const WorldState& b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  StateJump j;
  j.house = glm::length(a.house_position - b.house_position);
  if (a.balloons.size() != b.balloons.size()) {
    j.balloons = j.knots = j.strings = kInf;
    return j;
  }
  std::vector<Vec3> xa, va, xb, vb;
  for (size_t i = 0; i < a.balloons.size(); ++i) {
    const BalloonState &p = a.balloons[i], &q = b.balloons[i];
    j.balloons = std::max(j.balloons, glm::length(p.position - q.position));
    const Vec3 kp = p.position - p.axis() * (p.offset + p.small_radius);
    const Vec3 kq = q.position - q.axis() * (q.offset + q.small_radius);
    j.knots = std::max(j.knots, glm::length(kp - kq));
    a.string_of(i, a.string_points, xa, va);
    b.string_of(i, a.string_points, xb, vb);
    for (size_t k = 0; k < xa.size() && k < xb.size(); ++k)
      j.strings = std::max(j.strings, glm::length(xa[k] - xb[k]));
  }
  if (a.curtain_x.size() != b.curtain_x.size()) {
    j.curtains = kInf;
    return j;
  }
  for (size_t k = 0; k < a.curtain_x.size(); ++k)
    j.curtains = std::max(j.curtains, glm::length(a.curtain_x[k] - b.curtain_x[k]));
  return j;
}

}  // namespace lahaut
