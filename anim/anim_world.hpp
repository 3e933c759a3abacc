// AnimWorld: the animation layer beside the physics. Owns the flock and the exhaust and steps
// them at the physics' fixed timestep from the world's snapshot (house pose and velocity,
// balloons, thrust: the motor boosts while thrust != 0, the same state that pushes the house).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "anim/anim_snapshot.hpp"
#include "anim/anim_spec.hpp"
#include "anim/exhaust.hpp"
#include "anim/flock.hpp"
#include "snapshot.hpp"

namespace lahaut::anim {

// The balloons of a snapshot as obstacle spheres, one per balloon enclosing both of its
// collider spheres (out is reused).
void balloon_spheres(const WorldSnapshot& snap, std::vector<Sphere>& out);

// What the flock sees in a snapshot; `balloons` must outlive the result.
FlockInputs flock_inputs(const WorldSnapshot& snap, float ground_height,
                         std::span<const Sphere> balloons);

class AnimWorld {
 public:
  AnimWorld() = default;
  explicit AnimWorld(const AnimSpec& spec, float ground_height = 0.0f) {
    reset(spec, ground_height);
  }
  void reset(const AnimSpec& spec, float ground_height = 0.0f);
  // Live parameters (bird count and pipe count need a reset).
  void set_params(const AnimSpec& spec);

  // One fixed step after the physics' step that produced snap.
  void step(double dt, const WorldSnapshot& snap);

  const Flock& flock() const { return flock_; }
  Flock& flock() { return flock_; }
  const Exhaust& exhaust() const { return exhaust_; }
  bool has_birds() const { return flock_.size() > 0; }
  double time() const { return time_; }
  // Figures against the house of the last step.
  FlockFigures flock_figures() const;
  uint64_t state_hash() const;
  // What the renderer draws of the last step (out is reused): birds (flock_.spec().draw_scale),
  // pipes with their radius profiles, smoke and flame billboards.
  void snapshot(AnimSnapshot& out) const;

 private:
  AnimSpec spec_;
  float ground_ = 0.0f;
  double time_ = 0.0;
  Flock flock_;
  Exhaust exhaust_;
  std::vector<Sphere> balloons_;  // scratch, reused
  FlockInputs last_;              // house of the last step (balloons span not kept)
};

}  // namespace lahaut::anim
