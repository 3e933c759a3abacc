// The soft-body solver of the tuned world: Bullet's default solver (btDefaultSoftBodySolver,
// which steps each active soft body with Bullet's own code), except that a body with nothing but
// links to solve (a string: no clusters, anchors, contacts, velocity or drift passes) runs
// Bullet's link solver directly. btSoftBody::solveConstraints would first and last apply and damp
// its (absent) clusters, allocating two node-sized arrays each time: a tenth of the step at
// 10,000 balloons. The result is the same, bit for bit. Ropes, having no faces, also skip the
// face-normal update that only aerodynamics and drawing of faces would read.
#pragma once

#include <BulletSoftBody/btDefaultSoftBodySolver.h>

namespace lahaut::bullet {

class LeanSoftBodySolver : public btDefaultSoftBodySolver {
 public:
  void solveConstraints(btScalar solverdt) override;
  void updateSoftBodies() override;
};

}  // namespace lahaut::bullet
