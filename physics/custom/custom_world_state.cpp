// CustomBackend::export_state / build_from: the hot swap's side of the custom solver. Exporting
// writes a balloon's axis as the shortest turn of +y onto it (as Bullet leans a new balloon) and
// a sleeping string, which keeps only its ends, as the straight line it is drawn as. Building
// from a state lays the balloons, strings and curtains where the state has them, every string
// awake (it falls asleep again by itself once at rest), the solver's slots and contact list made
// afresh at the first step; the curtains' springs keep the rest lengths build() gives them.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "custom/custom_backend.hpp"

namespace lahaut {
namespace {

// The shortest rotation of +y onto the unit vector u (upside down: a half turn about x).
glm::dquat arc_from_up(const Vec3& u) {
  const Vec3 up{0.0, 1.0, 0.0};
  const double c = glm::dot(up, u);
  if (c < -1.0 + 1e-12) return glm::dquat(0.0, 1.0, 0.0, 0.0);
  const Vec3 axis = glm::cross(up, u);
  return glm::normalize(glm::dquat(1.0 + c, axis.x, axis.y, axis.z));
}

}  // namespace

WorldState CustomBackend::export_state() const {
  WorldState w;
  w.time = time_;
  w.steps = steps_;
  w.house_position = house_.p;
  w.house_velocity = house_.v;
  w.thrust = thrust_;
  w.spawn_rng = factory_->rng_state();
  const custom::BalloonSet& b = balloons_;
  for (int i = 0; i < b.size(); ++i) {
    BalloonState s;
    s.position = b.p[i], s.velocity = b.v[i];
    s.orientation = arc_from_up(b.u[i]);
    s.attached = b.attached[i] != 0;
    s.free_age = b.free_age[i];
    s.anchor = b.anchor[i], s.color = b.color[i];
    s.radius = b.radius[i], s.small_radius = b.small_radius[i];
    s.offset = b.offset[i], s.string_length = b.length[i];
    w.balloons.push_back(s);
  }
  const int n = strings_.particles();
  w.string_points = n;
  for (int s = 0; s < strings_.size(); ++s) {
    const Vec3* px = strings_.points(s);
    const Vec3* pv = strings_.velocities(s);
    for (int k = 0; k < n; ++k) {
      if (strings_.awake[s]) {
        w.string_x.push_back(px[k]), w.string_v.push_back(pv[k]);
        continue;
      }
      const double t = static_cast<double>(k) / (n - 1);
      w.string_x.push_back(px[0] + t * (px[n - 1] - px[0]));
      w.string_v.push_back(pv[0] + t * (pv[n - 1] - pv[0]));
    }
  }
  w.curtain_count = curtains_.count();
  w.curtain_rows = curtains_.rows();
  w.curtain_cols = curtains_.cols();
  w.curtain_x = curtains_.x;
  w.curtain_v = curtains_.v;
  return w;
}

void CustomBackend::build_from(const SceneSpec& spec, const WorldState& state) {
  if (!state.consistent()) throw StateError("world state malformed: its arrays disagree with its counts");
  // As build() does, less the canopy's layout (the state has the balloons).
  spec_ = spec;
  factory_.reset();
  factory_.emplace(spec_);
  factory_->set_rng_state(state.spawn_rng);
  time_ = state.time;
  last_dt_ = 0.0;
  steps_ = state.steps;
  thrust_ = state.thrust;
  house_ = custom::HouseState{};
  house_.p = state.house_position;
  house_.v = state.house_velocity;

  const int capacity = std::max({spec_.balloon_capacity(), std::max(0, spec_.balloons.count),
                                 static_cast<int>(state.balloons.size())});
  balloons_.reset(capacity);
  strings_.reset(spec_.strings, capacity);
  keep_.reserve(capacity);
  const int n = strings_.particles();
  std::vector<Vec3> x, v;
  for (size_t i = 0; i < state.balloons.size(); ++i) {
    const BalloonState& s = state.balloons[i];
    const BalloonInit init{s.position, s.velocity, s.anchor, s.radius, s.small_radius,
                           s.offset,   s.string_length, s.color};
    balloons_.add(init, house_.p);
    const int b = balloons_.size() - 1;
    balloons_.u[b] = glm::normalize(s.axis());
    balloons_.attached[b] = s.attached ? 1 : 0;
    balloons_.free_age[b] = s.free_age;
    strings_.add(balloons_.anchor_world(b, house_.p), balloons_.knot(b), house_.v, s.velocity);
    state.string_of(i, n, x, v);
    if (static_cast<int>(x.size()) == n) {
      std::copy(x.begin(), x.end(), strings_.points(b));
      std::copy(v.begin(), v.end(), strings_.v.begin() + static_cast<ptrdiff_t>(b) * n);
    }
    strings_.free_end[b] = s.attached ? 0 : 1;
  }

  // The curtains' springs take their rest lengths from where build() hangs them; then they move
  // with the house, and take the particles the state has (a curtain it lacks stays as hung).
  Vec3 house0 = spec_.house.position;
  house0.y = std::max(house0.y, spec_.ground.height);
  curtains_.build(spec_.curtains, house0);
  for (Vec3& p : curtains_.x) p += house_.p - house0;
  if (state.curtain_rows == curtains_.rows() && state.curtain_cols == curtains_.cols()) {
    const size_t common = std::min(curtains_.x.size(), state.curtain_x.size());
    std::copy(state.curtain_x.begin(), state.curtain_x.begin() + common, curtains_.x.begin());
    std::copy(state.curtain_v.begin(), state.curtain_v.begin() + common, curtains_.v.begin());
  }
  stats_ = StepStats{};
  string_measure_.reset();
  watch_ = SoundnessWatch{};
  watch_finding_.clear();
  solver_.invalidate();
  solver_.begin_step(balloons_);
  measure(0.0);
}

}  // namespace lahaut
