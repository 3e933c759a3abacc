#include "balloon_factory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lahaut {

BalloonFactory::BalloonFactory(const SceneSpec& spec) : spec_(spec), rng_(spec.seed ^ 0xB411005ull) {}

BalloonInit BalloonFactory::draw_balloon() {
  const BalloonSpec& b = spec_.balloons;
  const StringSpec& st = spec_.strings;
  BalloonInit out{};
  const double s = rng_.uniform(b.scale_min, b.scale_max);
  out.radius = b.radius * s;
  out.small_radius = out.radius * b.small_ratio;
  out.offset = b.sphere_offset * s;
  out.string_length = st.length + rng_.uniform(0.0, st.length_jitter);
  out.color = b.palette.empty() ? Vec3{1.0, 0.2, 0.2} : b.palette[rng_.below(static_cast<int>(b.palette.size()))];
  // Uniform in a disc of radius anchor_spread around the chimney, in the horizontal plane.
  const double rr = st.anchor_spread * std::sqrt(rng_.uniform());
  const double ra = rng_.uniform(0.0, 2.0 * std::numbers::pi);
  out.anchor = spec_.house.chimney + Vec3{rr * std::cos(ra), 0.0, rr * std::sin(ra)};
  return out;
}

std::vector<BalloonInit> BalloonFactory::initial() {
  const int n = spec_.balloons.count;
  std::vector<BalloonInit> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(draw_balloon());
  if (n == 0) return out;

  // Shells of hexagonally packed balloons over a cap of the sphere around the chimney, from the
  // tether's full reach inward, so that the canopy starts nearly free of overlaps.
  const double mean_r = spec_.balloons.radius * 0.5 * (spec_.balloons.scale_min + spec_.balloons.scale_max);
  double max_reach = 0.0;
  for (const auto& b : out) max_reach = std::max(max_reach, b.reach());
  const double cap = 70.0 * std::numbers::pi / 180.0;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const Vec3 house = spec_.house.position;
  int placed = 0;
  for (int shell = 0; placed < n; ++shell) {
    const double d = std::max(0.6, max_reach - shell * 2.0 * mean_r);
    const double area = 2.0 * std::numbers::pi * d * d * (1.0 - std::cos(cap));
    int in_shell = std::max(1, static_cast<int>(area / (2.0 * std::sqrt(3.0) * mean_r * mean_r)));
    if (d <= 0.6) in_shell = n - placed;  // innermost: take the rest, contacts will sort them out
    in_shell = std::min(in_shell, n - placed);
    for (int k = 0; k < in_shell; ++k, ++placed) {
      BalloonInit& b = out[placed];
      // Fibonacci spiral over the cap: even spacing without a grid's seams.
      const double cos_t = 1.0 - (1.0 - std::cos(cap)) * (k + 0.5) / in_shell;
      const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
      const double phi = golden * k + shell * 0.7;
      const Vec3 dir{sin_t * std::cos(phi), cos_t, sin_t * std::sin(phi)};
      b.position = house + b.anchor + std::min(d, b.reach()) * dir;
      b.velocity = Vec3{0.0};
    }
  }
  return out;
}

BalloonInit BalloonFactory::spawn(const Vec3& house_position) {
  BalloonInit b = draw_balloon();
  const double theta = rng_.uniform(0.0, 2.0 * std::numbers::pi);
  const double v = spec_.balloons.spawn_speed;
  b.position = house_position + b.anchor + Vec3{0.0, spec_.balloons.spawn_height, 0.0};
  b.velocity = Vec3{v * std::cos(theta), v, v * std::sin(theta)};
  return b;
}

}  // namespace lahaut
