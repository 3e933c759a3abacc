#version 330 core
// Shadow pass for the birds: the same blend and placement as bird.vert, depth only.
layout(location = 0) in vec3 a_position_up;
layout(location = 2) in vec3 a_position_down;
layout(location = 4) in vec4 a_position_scale;
layout(location = 5) in vec4 a_rotation;
layout(location = 6) in float a_flap;
uniform mat4 u_light_matrix;

vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

void main() {
  vec3 p = mix(a_position_up, a_position_down, a_flap);
  gl_Position = u_light_matrix * vec4(a_position_scale.xyz + rotate(a_rotation, p * a_position_scale.w), 1.0);
}
