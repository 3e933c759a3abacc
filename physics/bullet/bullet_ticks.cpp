// Bullet's internal tick callbacks: where the shared forces are applied (before each tick) and
// where the tethers, the ground and the pinned string and curtain nodes are enforced (after the
// rigid bodies have moved and before Bullet solves the soft bodies' links).
#include "bullet_scene.hpp"

namespace lahaut::bullet {

namespace {

// Gravity is applied by stepSimulation itself (one tick per call, forces cleared after it).
void pre_tick(btDynamicsWorld* world, btScalar dt) {
  Scene& s = *static_cast<Scene*>(world->getWorldUserInfo());
  apply_house_forces(s);
  apply_balloon_forces(s, dt);
  apply_curtain_forces(s);
}

void post_tick(btDynamicsWorld* world, btScalar) {
  Scene& s = *static_cast<Scene*>(world->getWorldUserInfo());
  add_tether_pull(s);
  clamp_house_to_ground(s);
  enforce_tethers(s);
  pin_ropes(s);
  pin_curtains(s);
}

}  // namespace

void install_tick_callbacks(Scene& s) {
  s.world->setInternalTickCallback(&pre_tick, &s, true);
  s.world->setInternalTickCallback(&post_tick, &s, false);
}

}  // namespace lahaut::bullet
