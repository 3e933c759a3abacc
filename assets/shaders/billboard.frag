#version 330 core
// Soft round particles, premultiplied alpha (blend ONE, ONE_MINUS_SRC_ALPHA, drawn back to
// front). Smoke is lit by the sky and the sun and covers what is behind it; a flame is hot
// at its centre (whiter) and adds most of its light (part of it leaves the alpha).
#include "common.glsl"
in vec2 v_corner;
in vec4 v_color;
in float v_glow;
in vec3 v_world;
out vec4 o_color;
void main() {
  float r2 = dot(v_corner, v_corner);
  if (r2 >= 1.0) discard;
  float soft = (1.0 - r2) * (1.0 + r2) * (1.0 - 0.5 * r2);  // 1 at the centre, 0 at the rim, smooth
  float a = v_color.a * soft;
  vec3 rgb;
  if (v_glow > 0.5) {
    rgb = mix(v_color.rgb, vec3(1.0, 0.95, 0.6), 0.2 * soft * soft);
  } else {
    rgb = v_color.rgb * (0.35 * sky_light(vec3(0.0, 1.0, 0.0)) + 0.12 * u_sun_color);
  }
  vec4 c = finish(rgb, v_world, a);
  // Flames: additive for most of their light (alpha kept low), smoke: plain over.
  float coverage = v_glow > 0.5 ? 0.85 * a : a;
  o_color = vec4(c.rgb * a, coverage);
}
