// BulletBackend: the Bullet Physics solver (btSoftRigidDynamicsWorld: rigid balloons and house,
// soft-body ropes and curtains) behind the Backend interface. The forces come from forces.hpp
// through Bullet's internal tick callbacks, so it pushes on the same numbers as the custom solver.
#pragma once

#include <memory>
#include <string>

#include "backend.hpp"
#include "bullet_replay_log.hpp"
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
  // The scene and the controls since it was built; restoring builds it again and replays them
  // (bullet_replay_log.hpp says why): it takes as long as those steps took.
  std::vector<uint8_t> save_state() const override;
  void restore_state(const std::vector<uint8_t>& state) override;
  bool restore_replays() const override { return true; }
  // The hot swap (bullet_world_state.cpp).
  WorldState export_state() const override;
  void build_from(const SceneSpec& spec, const WorldState& state) override;

 private:
  // The start of build() and build_from(): the previous world freed, a new scene for `spec`
  // (its tuning, tick and balloon factory) with its world, ground and house.
  std::unique_ptr<bullet::Scene> new_scene(const SceneSpec& spec);

  bullet::Tuning tuning_;
  std::string name_;
  std::unique_ptr<bullet::Scene> scene_;  // null until build()
  bullet::ReplayLog log_;
  int64_t steps_ = 0;  // steps since t = 0 (a world built from a state starts at its count)
};

}  // namespace lahaut
