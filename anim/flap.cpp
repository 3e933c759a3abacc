#include "anim/flap.hpp"

#include <cmath>

namespace lahaut::anim {

float flap_alpha(double u, double e) {
  const double f = u - std::floor(u);
  return static_cast<float>(-e + (1.0 + 2.0 * e) * std::abs(2.0 * (f * f * f - 0.5)));
}

float flap_weight(double t, double speed, double e, double phase) {
  return flap_alpha(speed * t + phase, e);
}

}  // namespace lahaut::anim
