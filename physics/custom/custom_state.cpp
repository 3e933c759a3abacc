// CustomBackend::save_state / restore_state: a real serialisation. Every array that carries over
// from one step to the next is written bit for bit (house, balloons, strings, curtains, the
// solver's slot order and contact list, the balloon factory's random generator), with the scene
// as TOML (live parameters included). What is derived from those (the strings' factorisation,
// the curtains' springs, the statistics) is made again on restoring.
#include <utility>

#include "custom/custom_backend.hpp"
#include "scene_state.hpp"

namespace lahaut {
namespace {

constexpr uint32_t kVersion = 1;

void put_balloons(StateWriter& w, const custom::BalloonSet& b) {
  w.tag("BALL");
  w.put(b.p), w.put(b.v), w.put(b.u), w.put(b.anchor), w.put(b.color);
  w.put(b.radius), w.put(b.small_radius), w.put(b.offset), w.put(b.length), w.put(b.reach);
  w.put(b.free_age), w.put(b.attached);
}

void get_balloons(StateReader& r, custom::BalloonSet& b) {
  r.expect("BALL");
  r.get(b.p), r.get(b.v), r.get(b.u), r.get(b.anchor), r.get(b.color);
  r.get(b.radius), r.get(b.small_radius), r.get(b.offset), r.get(b.length), r.get(b.reach);
  r.get(b.free_age), r.get(b.attached);
  const size_t n = b.p.size();
  for (size_t m : {b.v.size(), b.u.size(), b.anchor.size(), b.color.size(), b.radius.size(),
                   b.small_radius.size(), b.offset.size(), b.length.size(), b.reach.size(),
                   b.free_age.size(), b.attached.size()})
    if (m != n) throw StateError("state malformed: the balloon arrays differ in length");
  if (static_cast<int>(n) > b.capacity())
    throw StateError("state malformed: more balloons than the scene has room for");
}

void put_strings(StateWriter& w, const custom::StringSet& s) {
  w.tag("STRG");
  w.put(s.x), w.put(s.v), w.put(s.awake), w.put(s.free_end), w.put(s.awake_time), w.put(s.sleep_rel);
}

void get_strings(StateReader& r, custom::StringSet& s, size_t balloons) {
  r.expect("STRG");
  r.get(s.x), r.get(s.v), r.get(s.awake), r.get(s.free_end), r.get(s.awake_time), r.get(s.sleep_rel);
  const size_t points = balloons * static_cast<size_t>(s.particles());
  if (s.x.size() != points || s.v.size() != points || s.awake.size() != balloons ||
      s.free_end.size() != balloons || s.awake_time.size() != balloons ||
      s.sleep_rel.size() != balloons)
    throw StateError("state malformed: the string arrays do not match the balloons");
}

}  // namespace

std::vector<uint8_t> CustomBackend::save_state() const {
  StateWriter w;
  w.tag("LHCS");
  w.put(kVersion);
  put_scene(w, spec_);
  w.put(time_), w.put(last_dt_), w.put(steps_), w.put(thrust_);
  w.put(house_.p), w.put(house_.v), w.put(house_.accel);
  w.put(factory_->rng_state());
  put_balloons(w, balloons_);
  put_strings(w, strings_);
  w.tag("CURT");
  w.put(curtains_.x), w.put(curtains_.v);
  solver_.save(w);
  // The soundness watch's counters and finding (a block older states lack: read as none).
  w.tag("SNDW");
  w.put<int32_t>(watch_.overlap_steps), w.put<int32_t>(watch_.stretch_steps), w.put<int32_t>(watch_.energy_steps);
  w.put(watch_finding_);
  w.tag("SNDO");  // the outrun lag, added later (older states lack it: read as 0)
  w.put<double>(watch_.outrun_lag);
  w.tag("PULL");  // the tethers' pull on the house, added later (older states lack it: none)
  w.put(house_.pull);
  return std::move(w.bytes());
}

void CustomBackend::restore_state(const std::vector<uint8_t>& bytes) {
  // Everything is read into new parts first: bytes that do not read leave this world as it was.
  StateReader r(bytes);
  r.expect("LHCS");
  if (r.get<uint32_t>() != kVersion) throw StateError("state of another version of the custom backend");
  SceneSpec spec = get_scene(r);
  const double time = r.get<double>();
  const double last_dt = r.get<double>();
  const int64_t steps = r.get<int64_t>();
  const Vec3 thrust = r.get<Vec3>();
  custom::HouseState house;
  r.get(house.p), r.get(house.v), r.get(house.accel);
  const uint64_t rng = r.get<uint64_t>();

  const int capacity = std::max(spec.balloon_capacity(), std::max(0, spec.balloons.count));
  custom::BalloonSet balloons;
  balloons.reset(capacity);
  get_balloons(r, balloons);
  custom::StringSet strings;
  strings.reset(spec.strings, capacity);
  get_strings(r, strings, balloons.p.size());
  // The curtains' springs take their rest lengths from where build() hung them.
  Vec3 house0 = spec.house.position;
  house0.y = std::max(house0.y, spec.ground.height);
  custom::CurtainSet curtains;
  curtains.build(spec.curtains, house0);
  const size_t cloth = curtains.x.size();
  r.expect("CURT");
  r.get(curtains.x), r.get(curtains.v);
  if (curtains.x.size() != cloth || curtains.v.size() != cloth)
    throw StateError("state malformed: the curtains do not match the scene");
  custom::BalloonSolver solver;
  solver.load(r);
  if (solver.slots() != balloons.size() && solver.slots() != 0)
    throw StateError("state malformed: the solver's slots do not match the balloons");
  SoundnessWatch watch;
  std::string watch_finding;
  if (!r.done()) {
    r.expect("SNDW");
    watch.overlap_steps = r.get<int32_t>(), watch.stretch_steps = r.get<int32_t>();
    watch.energy_steps = r.get<int32_t>();
    r.get(watch_finding);
  }
  if (!r.done()) {
    r.expect("SNDO");
    watch.outrun_lag = r.get<double>();
  }
  if (!r.done()) {
    r.expect("PULL");
    r.get(house.pull);
  }
  if (!r.done()) throw StateError("state malformed: bytes left over at the end");

  spec_ = std::move(spec);
  factory_.reset();
  factory_.emplace(spec_);
  factory_->set_rng_state(rng);
  time_ = time;
  last_dt_ = last_dt;
  steps_ = steps;
  thrust_ = thrust;
  house_ = house;
  balloons_ = std::move(balloons);
  strings_ = std::move(strings);
  curtains_ = std::move(curtains);
  solver_ = std::move(solver);
  keep_.reserve(capacity);
  choose_threads(true);  // the new parts take the worker
  stats_ = StepStats{};
  string_measure_.reset();
  watch_ = watch;
  watch_finding_ = std::move(watch_finding);
  measure(0.0);
}

}  // namespace lahaut
