#version 330 core
// Latex balloon: wrapped diffuse (light creeps round the terminator), sun shining through
// when backlit, a small bright specular highlight and a broad sheen, a soft Fresnel rim of sky.
#include "common.glsl"
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
in float v_local_y;
out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_camera_pos - v_world);
  if (dot(n, v) < 0.0 && !gl_FrontFacing) n = -n;
  vec3 albedo = v_color;
  float knot = smoothstep(-1.25, -1.45, v_local_y);  // the neck and knot: darker, matte
  albedo *= mix(1.0, 0.7, knot);
  float ndl = dot(n, u_towards_sun);
  float wrap = max((ndl + 0.4) / 1.4, 0.0);
  float vis = sun_visibility(v_world, n);
  vec3 diffuse = albedo * (sky_light(n) * 0.55 + u_sun_color * wrap * mix(0.25, 1.0, vis) * 0.85);
  float back = pow(max(dot(-v, u_towards_sun), 0.0), 4.0);
  vec3 through = albedo * u_sun_color * back * 0.35;
  vec3 h = normalize(v + u_towards_sun);
  float nh = max(dot(n, h), 0.0);
  float gloss = 1.0 - knot;
  vec3 spec = u_sun_color * (1.6 * pow(nh, 120.0) + 0.08 * pow(nh, 10.0)) * vis * gloss;
  float fresnel = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  vec3 rim = (albedo * 0.45 + u_sky_ambient * 0.3) * fresnel * gloss;
  o_color = finish(diffuse + through + spec + rim, v_world, 1.0);
}
