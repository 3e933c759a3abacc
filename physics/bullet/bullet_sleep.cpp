// Sleeping (Tuning::sleeping). Bullet puts an island of balloons to sleep once all of them have
// been slower than their thresholds for 2 s; a sleeping balloon is neither integrated nor solved,
// and its pairs skip the narrow phase. Under house.lift_model "seed" the tethers tie the balloons to
// Bullet's fixed body, not to the house, so Bullet does not know that the house moving must move
// them: the house moving, a control, or a balloon added or released wakes every balloon here.
// Under "tethers" each tether joins its balloon to the house, which never sleeps (it holds the
// balloons' lift): the canopy is one island with the house and stays awake. The rope of a
// sleeping balloon sleeps with it (Bullet's soft-body solver skips inactive bodies): both its
// ends are still.
#include <cmath>

#include "bullet_convert.hpp"
#include "bullet_scene.hpp"

namespace lahaut::bullet {

namespace {

double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

void wake_all(Scene& s) {
  for (auto& b : s.balloons) {
    if (b->body->getActivationState() != ACTIVE_TAG) b->body->activate(true);
    b->body->setDeactivationTime(0);
    if (b->rope->getActivationState() != ACTIVE_TAG) b->rope->forceActivationState(ACTIVE_TAG);
  }
  s.asleep = false;
}

}  // namespace

void update_sleep(Scene& s) {
  if (!s.tuning.sleeping) return;
  const Vec3 base = house_base(s);
  const bool house_moves = length(house_velocity(s)) > s.tuning.wake_house_speed ||
                           (s.asleep && length(base - s.asleep_at) > s.tuning.wake_house_drift);
  // Gusts blow on the canopy all the time: it never rests while they are on.
  const bool pushed = s.thrust.x != 0.0 || s.thrust.y != 0.0 || s.thrust.z != 0.0 || s.gusts.on();
  if (s.wake_request || house_moves || pushed) {
    s.wake_request = false;
    wake_all(s);
    return;
  }
  bool any = false;
  for (auto& b : s.balloons) {
    const bool sleeping = b->body->getActivationState() == ISLAND_SLEEPING;
    any = any || sleeping;
    const int rope_state = sleeping ? ISLAND_SLEEPING : ACTIVE_TAG;
    if (b->rope->getActivationState() == rope_state) continue;
    b->rope->forceActivationState(rope_state);
    if (sleeping)  // at rest with its balloon (Bullet zeroes a sleeping body's velocity too)
      for (int i = 0; i < b->rope->m_nodes.size(); ++i) b->rope->m_nodes[i].m_v.setZero();
  }
  if (any && !s.asleep) s.asleep_at = base;  // where the house was when the first ones slept
  s.asleep = any;
}

}  // namespace lahaut::bullet
