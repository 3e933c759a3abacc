// BulletBackend::save_state / restore_state: the replay record (bullet_replay_log.hpp) behind a
// tag and the backend's name; restoring builds the recorded scene again (from the state it was
// built from, after a hot swap) and replays it.
#include "bullet_backend.hpp"
#include "state_io.hpp"

namespace lahaut {
namespace {

// 2: the log may start from a world state (a hot swap). Version 1 states, which lack the mark,
// still load.
constexpr uint32_t kStateVersion = 2;

}  // namespace

std::vector<uint8_t> BulletBackend::save_state() const {
  StateWriter w;
  w.tag("LHBT");
  w.put(kStateVersion);
  w.put(name_);
  log_.save(w);
  return std::move(w.bytes());
}

void BulletBackend::restore_state(const std::vector<uint8_t>& bytes) {
  StateReader r(bytes);
  r.expect("LHBT");
  const uint32_t version = r.get<uint32_t>();
  if (version != kStateVersion && version != 1) throw StateError("state of another version of the bullet backend");
  std::string name;
  r.get(name);
  if (name != name_) throw StateError("state of backend '" + name + "', not '" + name_ + "'");
  const bullet::ReplayLog log = bullet::ReplayLog::load(r, version >= 2);
  if (!r.done()) throw StateError("state malformed: bytes left over at the end");
  if (log.built_from())
    build_from(log.built(), *log.built_from());
  else
    build(log.built());
  for (const bullet::ReplayLog::Entry& e : log.entries()) {
    if (e.is_params()) {
      update_params(log.params(e));
      continue;
    }
    for (uint64_t k = 0; k < e.repeat; ++k) step(e.dt, e.controls);
  }
}

}  // namespace lahaut
