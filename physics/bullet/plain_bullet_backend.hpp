// PlainBulletBackend ("bullet-plain"): the same scene on Bullet used plainly, the reference the
// tuned `bullet` backend is measured against (`lahaut bench --with-plain`, `lahaut compare`).
// One btSoftBody rope per balloon and Bullet's defaults everywhere: default collision filter (the
// strings are paired with everything near them), compound-compound collision for the two-sphere
// balloons, the dbvt broadphase with every object in it, 10 solver iterations, no sleeping (the
// balloons never deactivate, as the backend did before it was tuned). The forces, the tethers and
// the string model are the scene's and are shared with `bullet`, so both simulate the same thing.
// Not offered to users: the registry (backend_factory.cpp) lists it among the references
// (reference_backend_names()), not in backend_names(); make_backend("bullet-plain") makes one.
#pragma once

#include "bullet_backend.hpp"

namespace lahaut {

class PlainBulletBackend : public BulletBackend {
 public:
  PlainBulletBackend() : BulletBackend(bullet::Tuning::plain(), "bullet-plain") {}
};

}  // namespace lahaut
