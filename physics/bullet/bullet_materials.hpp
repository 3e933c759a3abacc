// How the scene's spring constants and damping rates map onto Bullet's position-based soft
// bodies (links solved as distance constraints with a per-iteration stiffness kLST in (0, 1],
// velocity damping kDP in [0, 1] applied once per tick).
//
// Stiffness: one implicit Euler step of a spring K between two particles of mass m corrects a
// fraction alpha = x / (1 + x), x = 2 K h^2 / m, of the relative stretch. Bullet applies kLST once
// per position iteration, so kLST = 1 - (1 - alpha)^(1 / iterations) corrects the same fraction per
// tick. In the quasi-static limit a link under a load F then stretches by about F / K, as the
// spring would (K = 300, m = 1, h = 1/60, 2 iterations: kLST = 0.074; curtains, m = 0.1,
// 6 iterations: kLST = 0.15).
// Damping: F = -c m v over a step h is v <- (1 - c h) v, and Bullet's v = (x - q)/h * (1 - kDP),
// so kDP = c h (strings: c = 8, h = 1/60 gives 0.133), clamped to [0, 1].
#pragma once

#include <algorithm>
#include <cmath>

namespace lahaut::bullet {

inline constexpr int kClothIterations = 6;

inline double pbd_stiffness(double k, double particle_mass, double h, int iterations) {
  if (!(k > 0.0) || !(particle_mass > 0.0) || !(h > 0.0)) return 1e-4;
  const double x = 2.0 * k * h * h / particle_mass;
  const double alpha = x / (1.0 + x);
  const double per_iteration = 1.0 - std::pow(1.0 - alpha, 1.0 / std::max(1, iterations));
  return std::clamp(per_iteration, 1e-4, 1.0);
}

inline double pbd_damping(double rate, double h) { return std::clamp(rate * h, 0.0, 1.0); }

}  // namespace lahaut::bullet
