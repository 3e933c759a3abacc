#version 330 core
// Opaque meshes (mode 0), window glass (mode 1: blended, reflects the sky), curtains (mode 2:
// fabric, lit on both sides, a little sun shining through), ground (mode 3: the texture at two
// scales, so its repeats do not show).
#include "common.glsl"
in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
uniform vec3 u_color;
uniform sampler2D u_texture;
uniform int u_use_texture;
uniform float u_specular;
uniform float u_shininess;
uniform float u_opacity;
uniform int u_two_sided;
uniform int u_mode;
uniform samplerCube u_sky;
out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  if (u_two_sided == 1 && !gl_FrontFacing) n = -n;
  vec3 v = normalize(u_camera_pos - v_world);
  vec3 albedo = u_color;
  if (u_use_texture == 1) albedo *= texture(u_texture, v_uv).rgb;
  if (u_mode == 3) {
    // Two more lookups, rotated and at scales that share no period with the first, so the
    // texture's patches do not line up in rows across the lawn.
    vec3 b = texture(u_texture, mat2(0.8, -0.6, 0.6, 0.8) * v_uv * 0.37 + vec2(0.37, 0.71)).rgb;
    vec3 c = texture(u_texture, mat2(-0.28, 0.96, -0.96, -0.28) * v_uv * 0.61 + vec2(0.13, 0.52)).rgb;
    albedo = albedo * 0.45 + b * 0.3 + c * 0.25;
  }
  if (u_mode == 2) {
    // Curtain fabric: soft vertical stripes and a hem.
    float stripe = smoothstep(0.55, 0.75, abs(fract(v_uv.x * 5.0) - 0.5) * 2.0);
    albedo = mix(albedo, albedo * vec3(0.78, 0.62, 0.62), stripe);
    albedo = mix(albedo, albedo * 0.7, step(0.93, v_uv.y));
  }
  float ndl = max(dot(n, u_towards_sun), 0.0);
  float vis = sun_visibility(v_world, n);
  vec3 h = normalize(v + u_towards_sun);
  float spec = u_specular * pow(max(dot(n, h), 0.0), u_shininess) * (u_shininess + 8.0) / 25.0;
  vec3 lit = albedo * (sky_light(n) + u_sun_color * ndl * vis) + u_sun_color * spec * vis * step(0.0, ndl);
  float alpha = 1.0;
  if (u_mode == 1) {
    float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
    vec3 reflected = texture(u_sky, reflect(-v, n)).rgb;
    lit = mix(albedo * 0.3, reflected, 0.12 + 0.7 * fresnel) + u_sun_color * spec * vis;
    alpha = mix(u_opacity, 1.0, fresnel);
  } else if (u_mode == 2) {
    lit += albedo * u_sun_color * 0.3 * max(dot(-n, u_towards_sun), 0.0) * vis;
    lit += albedo * 0.25;  // light from the room behind
  }
  o_color = finish(lit, v_world, alpha);
}
