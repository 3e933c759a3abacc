// Simulation::save_state / restore_state: the Simulation's own fields around the backend's bytes.
#include <utility>

#include "physics/scene_state.hpp"
#include "sim/simulation.hpp"

namespace lahaut {
namespace {

constexpr uint32_t kVersion = 1;

}  // namespace

std::vector<uint8_t> Simulation::save_state() const {
  StateWriter w;
  w.tag("LHSM");
  w.put(kVersion);
  w.put(backend_name_);
  put_scene(w, spec_);
  w.put<int64_t>(steps_);
  w.put(accumulator_);
  w.put(pending_.thrust);
  w.put<int32_t>(pending_.add_balloons), w.put<int32_t>(pending_.release_balloons);
  w.put(maxima_);
  w.put(backend_->save_state());
  return std::move(w.bytes());
}

void Simulation::restore_state(const std::vector<uint8_t>& bytes, const WorldState* instant) {
  StateReader r(bytes);
  r.expect("LHSM");
  if (r.get<uint32_t>() != kVersion) throw StateError("state of another version of lahaut");
  std::string name;
  r.get(name);
  SceneSpec spec = get_scene(r);
  const int64_t steps = r.get<int64_t>();
  const double accumulator = r.get<double>();
  Controls pending;
  r.get(pending.thrust);
  pending.add_balloons = r.get<int32_t>();
  pending.release_balloons = r.get<int32_t>();
  const RunMaxima maxima = r.get<RunMaxima>();
  std::vector<uint8_t> backend_bytes;
  r.get(backend_bytes);
  if (!r.done()) throw StateError("state malformed: bytes left over at the end");
  std::unique_ptr<Backend> backend;
  try {
    backend = make_backend(name);
  } catch (const std::exception&) {
    throw StateError("state of an unknown backend '" + name + "'");
  }
  // Either throws before anything here has changed.
  if (instant)
    backend->build_from(spec, *instant);
  else
    backend->restore_state(backend_bytes);

  spec_ = std::move(spec);
  backend_name_ = std::move(name);
  backend_ = std::move(backend);
  backend_->snapshot(snapshot_);
  accumulator_ = accumulator;
  pending_ = pending;
  steps_ = static_cast<long>(steps);
  step_ms_.clear();
  maxima_ = maxima;
  rebuild_anim();
}

}  // namespace lahaut
