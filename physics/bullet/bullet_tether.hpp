// A balloon's string as a constraint of Bullet's solver: the knot stays within the string's length
// of its anchor on the house, |knot - anchor| <= L, one unilateral row (the string pulls, never
// pushes) at the knot, so the pull also leans the balloon along its string. Solved together with
// the balloon-balloon contacts, the canopy's tethers and contacts agree: projecting the tethers
// after the solver (what the plain reference does, and what still runs here as a safety net)
// pulls balloons back into the neighbours the solver had just pushed them out of, which left the
// packed canopies overlapping by a sixth of a radius.
// The anchor follows the house without the house feeling the string: the scene's model gives the
// house its lift directly (forces::house_lift), so the other body is Bullet's fixed body.
#pragma once

#include <BulletDynamics/ConstraintSolver/btTypedConstraint.h>

namespace lahaut::bullet {

class TetherConstraint : public btTypedConstraint {
 public:
  // anchor: in the house's base frame (the base is half the house's height below its body
  // origin); knot: in the balloon's body frame.
  TetherConstraint(btRigidBody& balloon, const btRigidBody& house, btScalar house_half_height,
                   const btVector3& anchor, const btVector3& knot, btScalar length, btScalar erp);

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }

 private:
  btVector3 anchor_world() const;
  const btRigidBody& house_;
  btScalar half_height_;
  btVector3 anchor_, knot_;
  btScalar length_, erp_;
};

}  // namespace lahaut::bullet
