#version 330 core
// Exhaust pipe: a unit open cylinder (y in [0, 1], 32 rings) whose radius is scaled per ring
// by u_radius_profile (the animation layer's pipe wave), then placed by u_model.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform float u_radius_profile[32];
out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
void main() {
  int ring = clamp(int(floor(a_position.y * 31.0 + 0.5)), 0, 31);
  float r = u_radius_profile[ring];
  vec4 w = u_model * vec4(a_position.x * r, a_position.y, a_position.z * r, 1.0);
  v_world = w.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_uv = a_uv;
  gl_Position = u_view_proj * w;
}
