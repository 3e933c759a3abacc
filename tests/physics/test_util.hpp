// Helpers shared by the physics tests: stepping a backend for a stretch of simulated time.
#pragma once

#include <cmath>

#include "backend.hpp"

namespace lahaut::test {

// Steps `b` for `seconds` of simulated time at `dt`, with the same controls every step.
inline void run_for(Backend& b, double seconds, double dt, const Controls& c = {}) {
  const long n = std::lround(seconds / dt);
  for (long i = 0; i < n; ++i) b.step(dt, c);
}

// The same, calling check(b) after every step (for "never below the ground" style checks).
template <class Check>
void run_for(Backend& b, double seconds, double dt, const Controls& c, Check&& check) {
  const long n = std::lround(seconds / dt);
  for (long i = 0; i < n; ++i) {
    b.step(dt, c);
    check(b);
  }
}

inline Controls add(int n) {
  Controls c;
  c.add_balloons = n;
  return c;
}
inline Controls release(int n) {
  Controls c;
  c.release_balloons = n;
  return c;
}
inline Controls thrust(const Vec3& t) {
  Controls c;
  c.thrust = t;
  return c;
}

}  // namespace lahaut::test
