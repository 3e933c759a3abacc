// Wing-beat blend weight of the two bird shapes (wings up, wings down), the original's
// cubic factor with extrapolation: alpha = -e + (1 + 2e) |2 (frac(u)^3 - 0.5)|, u = speed t +
// phase. alpha spans [-e, 1 + e]; the renderer blends mix(shape_a, shape_b, alpha) per vertex.
#pragma once

namespace lahaut::anim {

// alpha as a function of the flap parameter u (cycles).
float flap_alpha(double u, double extrapolation);

// alpha at time t for a flap speed (cycles per second) and a phase (cycles).
float flap_weight(double t, double speed, double extrapolation, double phase = 0.0);

}  // namespace lahaut::anim
