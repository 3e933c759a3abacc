// BalloonFactory: the per-balloon random variation (size, string length, colour, anchor) and
// the initial canopy layout, drawn from the scene's seed. Both backends take their balloons
// from here, so they start from the same state and spawn the same balloons.
#pragma once

#include <vector>

#include "rng.hpp"
#include "scene_spec.hpp"

namespace lahaut {

struct BalloonInit {
  Vec3 position;       // big sphere centre, world
  Vec3 velocity;
  Vec3 anchor;         // attachment point of the string, house frame
  double radius;       // big sphere
  double small_radius;
  double offset;       // small sphere centre below the big one
  double string_length;
  Vec3 color;
  // Largest distance from the anchor to the big sphere centre: string + offset + small radius.
  double reach() const { return string_length + offset + small_radius; }
};

class BalloonFactory {
 public:
  explicit BalloonFactory(const SceneSpec& spec);
  // The scene's `balloons.count` balloons where buoyant tethered balloons come to rest: each as
  // high as its string and the others allow, none overlapping another, the house or the ground.
  std::vector<BalloonInit> initial();
  // One balloon for "add": spawn_height above the chimney, thrown up and out.
  BalloonInit spawn(const Vec3& house_position);
  // Where the random draws stand (Backend::save_state / restore_state).
  uint64_t rng_state() const { return rng_.state(); }
  void set_rng_state(uint64_t s) { rng_.set_state(s); }

  // Spacing of the layout's candidate lattice, in radii of the largest balloon.
  static constexpr double kLatticeStep = 0.6;
  // Most moves a balloon tries while floating up to where it rests.
  static constexpr int kSettleTries = 80;

 private:
  BalloonInit draw_balloon();
  double ball_length_offset();
  const SceneSpec& spec_;
  Rng rng_;
};

}  // namespace lahaut
