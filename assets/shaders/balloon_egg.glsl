// The balloon's egg in its own unit frame (balloon.obj without the knot): a sphere of radius 1
// above the equator, an ellipsoid of semi-axes (1, 1.45, 1) below it. Ray-cast by the impostors.
const float kEggLower = 1.45;

// Smallest t > 0 with o + t d on the unit sphere scaled by (1, sy, 1) and on its half
// (upper: y >= 0, else y <= 0); -1 when none.
float egg_half_hit(vec3 o, vec3 d, float sy, bool upper) {
  vec3 os = vec3(o.x, o.y / sy, o.z), ds = vec3(d.x, d.y / sy, d.z);
  float a = dot(ds, ds), b = dot(os, ds), c = dot(os, os) - 1.0;
  float disc = b * b - a * c;
  if (disc < 0.0) return -1.0;
  float s = sqrt(disc);
  for (int k = 0; k < 2; ++k) {
    float t = (-b + (k == 0 ? -s : s)) / a;
    float y = o.y + t * d.y;
    if (t > 0.0 && (upper ? y >= 0.0 : y <= 0.0)) return t;
  }
  return -1.0;
}

// The first hit of the ray o + t d (t > 0) on the egg, -1 when it misses; n: the outward
// normal there (unit, balloon frame).
float egg_hit(vec3 o, vec3 d, out vec3 n) {
  float tu = egg_half_hit(o, d, 1.0, true), tl = egg_half_hit(o, d, kEggLower, false);
  float t = tu < 0.0 ? tl : (tl < 0.0 ? tu : min(tu, tl));
  vec3 p = o + max(t, 0.0) * d;
  n = normalize(p.y >= 0.0 ? p : vec3(p.x, p.y / (kEggLower * kEggLower), p.z));
  return t;
}
