#version 330 core
// Birds: small dark silhouettes, lit on both sides (thin wings), a faint sheen from the sky.
#include "common.glsl"
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_color;
out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float ndl = max(dot(n, u_towards_sun), 0.0);
  float vis = sun_visibility(v_world, n);
  // Muted light (a feathered matte, seen against a bright sky): the silhouette reads dark, the
  // sunlit back a little lighter, so the wing beat shows.
  vec3 lit = u_color * (0.6 * sky_light(n) + 0.3 * u_sun_color * ndl * vis);
  o_color = finish(lit, v_world, 1.0);
}
