#include "bullet_tether.hpp"

#include <BulletDynamics/Dynamics/btRigidBody.h>

namespace lahaut::bullet {

namespace {
// The row is made when the knot is within this of the string's full length: it then lets the
// balloon reach the limit this tick and no further (a speculative row, like a contact).
constexpr btScalar kSlack = 0.25;
}  // namespace

TetherConstraint::TetherConstraint(btRigidBody& balloon, btRigidBody& house, bool pulls_house,
                                   btScalar house_half_height, const btVector3& anchor,
                                   const btVector3& knot, btScalar length, btScalar erp)
    : btTypedConstraint(kTetherConstraintType, balloon, pulls_house ? house : getFixedBody()),
      house_(house),
      pulls_house_(pulls_house),
      half_height_(house_half_height),
      anchor_(anchor),
      knot_(knot),
      length_(length),
      erp_(erp) {}

btVector3 TetherConstraint::anchor_world() const {
  return house_.getWorldTransform().getOrigin() - btVector3(0, half_height_, 0) + anchor_;
}

void TetherConstraint::getInfo1(btConstraintInfo1* info) {
  const btVector3 knot = m_rbA.getWorldTransform() * knot_;
  const btScalar gap = (knot - anchor_world()).length() - length_;
  active_ = gap > -kSlack;
  info->m_numConstraintRows = active_ ? 1 : 0;
  info->nub = 0;
}

void TetherConstraint::getInfo2(btConstraintInfo2* info) {
  const btTransform& t = m_rbA.getWorldTransform();
  const btVector3 knot = t * knot_;
  const btVector3 d = knot - anchor_world();
  const btScalar dist = d.length();
  const btVector3 n = dist > SIMD_EPSILON ? d / dist : btVector3(0, 1, 0);
  normal_ = n;
  const btVector3 arm = knot - t.getOrigin();
  // J v = inward speed of the knot, -n . (v + w x r); kept at least the target below.
  const btVector3 jl = -n, ja = -arm.cross(n);
  for (int k = 0; k < 3; ++k) {
    info->m_J1linearAxis[k] = jl[k];
    info->m_J1angularAxis[k] = ja[k];
  }
  if (pulls_house_) {
    // ... plus the anchor's outward speed, n . (V + W x r_B): the house feels the pull.
    const btVector3 arm_b = anchor_world() - house_.getCenterOfMassPosition();
    for (int k = 0; k < 3; ++k) {
      info->m_J2linearAxis[k] = n[k];
      info->m_J2angularAxis[k] = arm_b.cross(n)[k];
    }
  }
  const btScalar gap = dist - length_;
  // Beyond the length: pull back a part erp of it this tick; short of it: let it come no further
  // than the length. Relative to the anchor, which moves with the house.
  const btScalar fix = gap > 0 ? erp_ * gap : gap;
  // Under "seed" the anchor's speed is a target the balloon must match; under "tethers" it is in
  // the row itself.
  info->m_constraintError[0] = fix * info->fps + (pulls_house_ ? 0 : jl.dot(house_.getLinearVelocity()));
  info->m_lowerLimit[0] = 0;  // a string only pulls
  info->m_upperLimit[0] = SIMD_INFINITY;
}

}  // namespace lahaut::bullet
