// A balloon's string as a constraint of Bullet's solver: the knot stays within the string's length
// of its anchor on the house, |knot - anchor| <= L, one unilateral row (the string pulls, never
// pushes) at the knot, so the pull also leans the balloon along its string. Solved together with
// the balloon-balloon contacts, the canopy's tethers and contacts agree: projecting the tethers
// after the solver (what the plain reference does, and what still runs here as a safety net)
// pulls balloons back into the neighbours the solver had just pushed them out of, which left the
// packed canopies overlapping by a sixth of a radius.
// Under house.lift_model "tethers" the house is the constraint's second body: the row's impulse
// pulls it as much as it holds the balloon. Under "seed" the anchor follows the house without the
// house feeling the string (the scene's formula gives the house its lift, forces::house_lift), so
// the other body is Bullet's fixed body.
// Its type is one Bullet has no case for (kTetherConstraintType), so that the debug drawer and
// the serializer, which cast by type, skip it.
#pragma once

#include <BulletDynamics/ConstraintSolver/btTypedConstraint.h>

namespace lahaut::bullet {

constexpr btTypedConstraintType kTetherConstraintType =
    static_cast<btTypedConstraintType>(MAX_CONSTRAINT_TYPE + 1);

class TetherConstraint : public btTypedConstraint {
 public:
  // anchor: in the house's base frame (the base is half the house's height below its body
  // origin); knot: in the balloon's body frame. pulls_house: the house is the second body.
  TetherConstraint(btRigidBody& balloon, btRigidBody& house, bool pulls_house,
                   btScalar house_half_height, const btVector3& anchor, const btVector3& knot,
                   btScalar length, btScalar erp);

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }
  // The impulse the last tick's row gave the house (zero when it had no row).
  btVector3 house_impulse() const { return active_ ? normal_ * getAppliedImpulse() : btVector3(0, 0, 0); }

 private:
  btVector3 anchor_world() const;
  const btRigidBody& house_;
  bool pulls_house_;
  bool active_ = false;       // the last getInfo1 made a row
  btVector3 normal_{0, 1, 0};  // its direction, anchor to knot
  btScalar half_height_;
  btVector3 anchor_, knot_;
  btScalar length_, erp_;
};

}  // namespace lahaut::bullet
