#version 330 core
// Birds, instanced: the two morph targets (wings up, wings down) blended per vertex by the
// instance's flap weight (positions and normals alike), then scaled, rotated by the instance's
// quaternion (model +z forward, +y up) and placed at its position.
layout(location = 0) in vec3 a_position_up;
layout(location = 1) in vec3 a_normal_up;
layout(location = 2) in vec3 a_position_down;
layout(location = 3) in vec3 a_normal_down;
layout(location = 4) in vec4 a_position_scale;
layout(location = 5) in vec4 a_rotation;  // quaternion x, y, z, w
layout(location = 6) in float a_flap;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;

vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

void main() {
  vec3 p = mix(a_position_up, a_position_down, a_flap);
  vec3 n = mix(a_normal_up, a_normal_down, a_flap);
  vec3 w = a_position_scale.xyz + rotate(a_rotation, p * a_position_scale.w);
  v_world = w;
  v_normal = rotate(a_rotation, n);
  gl_Position = u_view_proj * vec4(w, 1.0);
}
