#include "bullet_replay_log.hpp"

#include "scene_state.hpp"

namespace lahaut::bullet {
namespace {

bool same(const Controls& a, const Controls& b) {
  return a.thrust == b.thrust && a.add_balloons == b.add_balloons &&
         a.release_balloons == b.release_balloons;
}

}  // namespace

void ReplayLog::record_step(double dt, const Controls& c) {
  if (!entries_.empty()) {
    Entry& last = entries_.back();
    if (!last.is_params() && last.dt == dt && same(last.controls, c)) {
      ++last.repeat;
      return;
    }
  }
  Entry e;
  e.dt = dt;
  e.controls = c;
  entries_.push_back(std::move(e));
}

void ReplayLog::record_params(const SceneSpec& spec) {
  Entry e;
  e.params = static_cast<int32_t>(params_.size());
  params_.push_back(spec);
  entries_.push_back(e);
}

uint64_t ReplayLog::steps() const {
  uint64_t n = 0;
  for (const Entry& e : entries_)
    if (!e.is_params()) n += e.repeat;
  return n;
}

void ReplayLog::save(StateWriter& w) const {
  w.tag("RLOG");
  put_scene(w, built_);
  w.put<uint8_t>(from_.has_value());
  if (from_) put_world_state(w, *from_);
  w.put<uint64_t>(entries_.size());
  for (const Entry& e : entries_) {
    w.put<uint8_t>(e.is_params());
    if (e.is_params()) {
      put_scene(w, params(e));
    } else {
      w.put(e.dt), w.put(e.controls.thrust);
      w.put<int32_t>(e.controls.add_balloons), w.put<int32_t>(e.controls.release_balloons);
      w.put(e.repeat);
    }
  }
}

ReplayLog ReplayLog::load(StateReader& r, bool with_origin) {
  r.expect("RLOG");
  ReplayLog log;
  log.built_ = get_scene(r);
  if (with_origin && r.get<uint8_t>() != 0) log.from_ = get_world_state(r);
  const uint64_t n = r.get<uint64_t>();
  for (uint64_t k = 0; k < n; ++k) {
    Entry e;
    if (r.get<uint8_t>() != 0) {
      e.params = static_cast<int32_t>(log.params_.size());
      log.params_.push_back(get_scene(r));
    } else {
      r.get(e.dt), r.get(e.controls.thrust);
      e.controls.add_balloons = r.get<int32_t>();
      e.controls.release_balloons = r.get<int32_t>();
      r.get(e.repeat);
      if (!(e.dt >= 0.0) || e.repeat == 0 || e.controls.add_balloons < 0 ||
          e.controls.release_balloons < 0)
        throw StateError("state malformed: a recorded step is out of range");
    }
    log.entries_.push_back(std::move(e));
  }
  return log;
}

}  // namespace lahaut::bullet
