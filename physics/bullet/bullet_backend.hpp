// BulletBackend: the Bullet Physics solver (btSoftRigidDynamicsWorld: rigid balloons and house,
// soft-body ropes and curtains) behind the Backend interface. The forces come from forces.hpp
// through Bullet's internal tick callbacks, so it pushes on the same numbers as the custom solver.
#pragma once

#include <memory>
#include <string>

#include "backend.hpp"
#include "bullet_tuning.hpp"

namespace lahaut {

namespace bullet {
struct Scene;
}

class BulletBackend : public Backend {
 public:
  BulletBackend();  // the tuned defaults, named "bullet"
  BulletBackend(const bullet::Tuning& tuning, std::string name);
  ~BulletBackend() override;
  BulletBackend(const BulletBackend&) = delete;
  BulletBackend& operator=(const BulletBackend&) = delete;

  std::string_view name() const override { return name_; }
  const bullet::Tuning& tuning() const { return tuning_; }
  void build(const SceneSpec& spec) override;
  void update_params(const SceneSpec& spec) override;
  void step(double dt, const Controls& controls) override;
  void snapshot(WorldSnapshot& out) const override;
  StepStats stats() const override;
  uint64_t state_hash() const override;
  double time() const override;

 private:
  bullet::Tuning tuning_;
  std::string name_;
  std::unique_ptr<bullet::Scene> scene_;  // null until build()
};

}  // namespace lahaut
