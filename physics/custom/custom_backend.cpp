// CustomBackend: building the world, live parameters, and the order of one step.
#include "custom/custom_backend.hpp"
#include "forces.hpp"
#include "scene_keys.hpp"
#include "step_clock.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>


namespace lahaut {

CustomBackend::CustomBackend() { build(SceneSpec{}); }
CustomBackend::~CustomBackend() = default;

void CustomBackend::set_threads(int threads) {
  threads_allowed_ = std::clamp(threads, 1, 2);
  worker_->set_threads(threads_allowed_);
  choose_threads(true);
}

void CustomBackend::choose_threads(bool again) {
  const bool want = worker_->threads() > 1 && balloons_.size() >= kParallelFromBalloons;
  if (want == parallel_ && !again) return;
  parallel_ = want;
  custom::Worker* w = want ? worker_.get() : nullptr;
  solver_.set_worker(w);
  strings_.set_worker(w);
}

custom::HouseFrame CustomBackend::house_frame() const {
  return {house_.p, house_.v, spec_.house.size, spec_.ground.height, factory_ ? factory_->canopy() : nullptr};
}

void CustomBackend::build(const SceneSpec& spec) {
  spec_ = spec;
  factory_.reset();
  factory_.emplace(spec_);
  time_ = 0.0;
  last_dt_ = 0.0;
  steps_ = 0;
  thrust_ = Vec3{0.0};
  house_ = custom::HouseState{};
  house_.p = spec_.house.position;
  house_.p.y = std::max(house_.p.y, spec_.ground.height);

  const int capacity = std::max(spec_.balloon_capacity(), std::max(0, spec_.balloons.count));
  balloons_.reset(capacity);
  strings_.reset(spec_.strings, capacity);
  keep_.reserve(capacity);
  for (const BalloonInit& b : factory_->initial()) {
    if (!balloons_.add(b, house_.p)) break;
    const int i = balloons_.size() - 1;
    strings_.add(balloons_.anchor_world(i, house_.p), balloons_.knot(i), house_.v, balloons_.v[i]);
  }
  curtains_.build(spec_.curtains, house_.p);
  start_fresh();
}

void CustomBackend::start_fresh() {
  choose_threads(true);
  stats_ = StepStats{};
  string_measure_.reset();
  watch_ = SoundnessWatch{};
  watch_finding_.clear();
  solver_.invalidate();
  solver_.begin_step(balloons_);
  measure(0.0);
}

void CustomBackend::watch() {
  if (stats_.diverged) return;
  double reach = 0.0;
  for (int i = 0; i < balloons_.size(); ++i) reach = std::max(reach, balloons_.reach[i]);
  const SoundnessWatch::Finding f =
      watch_.check(spec_, stats_, balloons_.size(), house_.p, house_.v, reach);
  if (f.part.empty()) return;
  watch_finding_ = divergence_report(f.part.c_str(), -1, f.why.c_str());
  stats_.diverged = true;
  stats_.divergence = watch_finding_;
}

// The live keys (scene_keys::copy_live) go into spec_, which the step reads every time (the
// balloon factory holds a reference to it: the spawn keys and the palette act on the next add);
// the strings and curtains keep their own copies of their parameters, refreshed here.
void CustomBackend::update_params(const SceneSpec& s) {
  scene_keys::copy_live(s, spec_);
  strings_.set_params(spec_.strings);  // refactors at the next step
  curtains_.set_params(spec_.curtains);
}

void CustomBackend::add_balloon() {
  if (balloons_.size() >= balloons_.capacity()) return;  // full: "add" does nothing
  std::vector<PlacedSphere> occupied;
  occupied.reserve(2 * static_cast<size_t>(balloons_.size()));
  for (int k = 0; k < balloons_.size(); ++k) {
    occupied.push_back({balloons_.p[k], balloons_.radius[k], balloons_.attached[k] != 0});
    occupied.push_back({balloons_.small_centre(k), balloons_.small_radius[k]});
  }
  const BalloonInit b = factory_->spawn(house_.p, occupied, house_.v);
  balloons_.add(b, house_.p);
  solver_.invalidate();
  const int i = balloons_.size() - 1;
  strings_.add(balloons_.anchor_world(i, house_.p), balloons_.knot(i), house_.v, balloons_.v[i]);
}

void CustomBackend::release_balloon() {
  const int i = balloons_.last_attached();
  if (i < 0) return;
  strings_.release(i, balloons_.anchor_world(i, house_.p), house_.v, balloons_.knot(i),
                   balloons_.v[i]);
  balloons_.release(i);
}

void CustomBackend::remove_expired() {
  const int n = balloons_.size();
  bool any = false;
  keep_.assign(n, 1);
  for (int i = 0; i < n; ++i)
    if (!balloons_.attached[i] && balloons_.free_age[i] >= spec_.balloons.free_lifetime) {
      keep_[i] = 0;
      any = true;
    }
  if (!any) return;
  balloons_.compact(keep_);
  strings_.compact(keep_);
  solver_.invalidate();
}

int CustomBackend::substeps(double dt) const {
  const int asked = std::max(1, spec_.substeps);
  const int needed = static_cast<int>(std::ceil(dt / (asked * kMaxSubstep) - 1e-9));
  return asked * std::clamp(needed, 1, 1000);
}

int CustomBackend::crossing_split(double h) const {
  const custom::BalloonSet& b = balloons_;
  double reach = 0.0, r_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < b.size(); ++i) {
    r_min = std::min(r_min, b.small_radius[i]);
    if (b.attached[i]) reach = std::max(reach, b.reach[i] + b.radius[i]);
  }
  const Vec3 chimney = house_.p + spec_.house.chimney;
  double v2_max = 0.0;
  for (int i = 0; i < b.size(); ++i) {
    const Vec3 d = b.p[i] - chimney, dv = b.v[i] - house_.v;
    if (b.attached[i] || glm::dot(d, d) <= reach * reach) v2_max = std::max(v2_max, glm::dot(dv, dv));
  }
  const double stride = std::sqrt(v2_max) * h / (kCrossingStride * r_min);
  return std::clamp(static_cast<int>(std::ceil(stride)), 1, kMaxCrossingSplit);
}

void CustomBackend::substep(double h, const Vec3& thrust) {
  // Velocities first, everything at its old position: the house, then the balloons' forces,
  // then their constraints against each other and the world (the house's new velocity).
  custom::house_update_velocity(house_, spec_, n_attached_, lift_units_, house_wind_, thrust, h);
  solver_.solve_velocities(spec_, house_frame(), h);
  custom::house_move(house_, spec_, h);
  // Whatever overlap is left is projected away; the velocity loses the approach that made it.
  solver_.project_positions(house_frame(), h);
  house_.pull = solver_.house_impulse();
}

void CustomBackend::step(double dt, const Controls& controls) {
  if (stats_.diverged) {
    stats_.step_ms = stats_.step_cpu_ms = 0.0;
    return;
  }
  const StepClock clock;
  thrust_ = controls.thrust;
  last_dt_ = dt;

  remove_expired();
  for (int k = 0; k < controls.release_balloons; ++k) release_balloon();
  for (int k = 0; k < controls.add_balloons; ++k) add_balloon();
  choose_threads();  // the count may have crossed kParallelFromBalloons

  if (dt > 0.0) {
    const Vec3 house_p0 = house_.p;
    n_attached_ = balloons_.attached_count();
    lift_units_ = balloons_.attached_lift_units(spec_);
    const int n = substeps(dt) * crossing_split(dt / substeps(dt));
    const double h = dt / n;
    gusts_.follow(spec_.air, spec_.seed);
    // The house's drag sees the gust where it is at the step's start, as the curtains do.
    house_wind_ = gusts_.wind(spec_.air.wind, house_.p, time_);
    solver_.set_gusts(&gusts_, time_);
    solver_.begin_step(balloons_);
    Vec3 pulled{0.0};
    for (int s = 0; s < n; ++s) {
      substep(h, controls.thrust);
      pulled += house_.pull;
    }
    solver_.end_step(balloons_);
    stats_.house_pull = forces::lift_by_tethers(spec_)
                            ? pulled / dt
                            : forces::house_lift(spec_, lift_units_, house_.p.y) +
                                  forces::seed_string_weight(spec_, n_attached_);
    // Backward Euler is stable at any step: once per step, after the balloons; their collisions
    // (strings.collide) push back on the balloons at the next step.
    strings_.step(dt, spec_.gravity, house_, balloons_);
    collide_strings();
    // The curtains hang in the gust at the house (one gust for both: they are a metre apart).
    curtains_.step(dt, house_p0, house_.p, gusts_.wind(spec_.air.wind, house_.p, time_));
    for (int i = 0; i < balloons_.size(); ++i)
      if (!balloons_.attached[i]) balloons_.free_age[i] += dt;
    time_ += dt;
  }
  ++steps_;

  measure(0.0);
  watch();
  stats_.step_ms = clock.wall_ms();
  stats_.step_cpu_ms = clock.thread_cpu_ms();
}

}  // namespace lahaut
