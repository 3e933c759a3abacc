// BalloonFactory: the per-balloon random variation (size, string length, colour, anchor) and
// the initial canopy layout, drawn from the scene's seed. Both backends take their balloons
// from here, so they start from the same state and spawn the same balloons.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "canopy_shape.hpp"
#include "rng.hpp"
#include "scene_spec.hpp"

namespace lahaut {

// A sphere already in the world (a balloon's big or small one), for spawn's room check.
struct PlacedSphere {
  Vec3 centre;
  double radius;
  bool canopy = false;  // an attached balloon's big sphere: the canopy's height range for spawn
};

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

// canopy.size_by_height: the scale of a balloon at height fraction t of the canopy (0 its bottom,
// 1 its top), r + (1 - r) t with r the key, t clamped to [0, 1]; 1 when the key is off.
double height_scale(const SceneSpec& spec, double t);
// b's two spheres and their offset times m (its string is not touched).
void scale_balloon(BalloonInit& b, double m);
// The largest height_scale over the canopy: what the layouts' lattices and grids must allow for.
inline double height_scale_max(const SceneSpec& spec) {
  return spec.canopy.size_by_height > 0.0 ? std::max(1.0, spec.canopy.size_by_height) : 1.0;
}

class BalloonFactory {
 public:
  // Throws SceneError when the scene's canopy.shape is not a usable solid (CanopyShape).
  explicit BalloonFactory(const SceneSpec& spec);
  // The scene's art-directed canopy shape (canopy.shape), nullptr when it has none: initial()
  // fills it (canopy_layout.hpp), and the backends' shaper force (canopy_shaper.hpp) reads it.
  const CanopyShape* canopy() const { return canopy_.get(); }
  // The scene's `balloons.count` balloons where buoyant tethered balloons come to rest: each as
  // high as its string and the others allow, none overlapping another, the house or the ground.
  // When the count is more than the scene's canopy holds, the canopy grows (see grown()).
  // With a canopy shape, the balloons fill the shape instead (or SceneError: it holds too few).
  std::vector<BalloonInit> initial();
  // The balloons a canopy shape's initial() lays out, drawn but not placed (sizes, anchors,
  // colours), the random draws left where they were: to measure what a shape holds
  // (pack_canopy) before choosing a count.
  std::vector<BalloonInit> initial_draws();
  // How much the last initial() grew the canopy's outer size (1: the scene's own canopy).
  double growth() const { return growth_; }
  // How many of the last initial()'s balloons the grown canopy still had no room for, and went on
  // a layer above it (place_above).
  int placed_above() const { return above_; }
  // One balloon for "add": spawn_height above the chimney, thrown up and out, when that spot is
  // clear of `occupied` (the balloons' spheres now, world frame). Otherwise it appears at rest,
  // moving with the house, at the free spot nearest to it (its string lengthened when that spot
  // is beyond its reach): never inside another balloon, the house or the ground.
  // canopy.size_by_height: it takes the scale of the height it is spawned at (spawn_height above
  // its anchor) in the canopy as it is (the lowest to the highest `canopy` sphere centre; with a
  // shape, the shape's bounds), clamped; its drawn size when there is no such range. Spawned
  // below the canopy, as spawn_height puts it, it is the size of the canopy's bottom.
  BalloonInit spawn(const Vec3& house_position, const std::vector<PlacedSphere>& occupied = {},
                    const Vec3& house_velocity = Vec3{0.0});
  // Where the random draws stand (Backend::save_state / restore_state).
  uint64_t rng_state() const { return rng_.state(); }
  void set_rng_state(uint64_t s) { rng_.set_state(s); }

  // Spacing of the layout's candidate lattice, in radii of the largest balloon.
  static constexpr double kLatticeStep = 0.6;
  // Most moves a balloon tries while floating up to where it rests.
  static constexpr int kSettleTries = 80;
  // Layouts tried, each with a larger canopy, before the balloons left over are stacked above
  // their anchors (contacts sort them out); each growth aims at the count with a 5% margin, so
  // two or three are enough in practice.
  static constexpr int kMaxGrowths = 12;

 private:
  BalloonInit draw_balloon(double jitter);
  double ball_length_offset(double jitter);
  // Places what it can of `out` (fills .position/.velocity); returns how many it placed. With
  // scale_lo < scale_hi (world heights), each balloon is scaled by height_scale at the height
  // fraction of its spot between them (canopy.size_by_height).
  int lay_out(std::vector<BalloonInit>& out, std::vector<uint8_t>& placed, double scale_lo = 0.0,
              double scale_hi = 0.0) const;
  // The balloons lay_out found no room for, above the canopy (free by construction).
  void place_above(std::vector<BalloonInit>& out, const std::vector<uint8_t>& placed);
  const SceneSpec& spec_;
  std::shared_ptr<const CanopyShape> canopy_;  // immutable: a copied factory shares it
  Rng rng_;
  double growth_ = 1.0;
  int above_ = 0;
};

}  // namespace lahaut
