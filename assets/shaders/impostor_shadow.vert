#version 330 core
// Shadow pass of the impostor balloons: each an octagon facing the sun around its egg's middle
// (8 corners of a triangle strip from gl_VertexID, in the order 0 1 7 2 6 3 5 4). No discard in
// the fragment stage (shadow.frag), so the depth test stays early and cheap.
layout(location = 3) in mat4 a_model;
uniform mat4 u_light_matrix;
uniform vec3 u_towards_sun;
void main() {
  float r = length(a_model[0].xyz);
  vec3 c = (a_model * vec4(0.0, -0.225, 0.0, 1.0)).xyz;
  vec3 helper = abs(u_towards_sun.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 right = normalize(cross(u_towards_sun, helper)), up = cross(right, u_towards_sun);
  int i = gl_VertexID;
  int k = (i & 1) == 0 ? (8 - i / 2) % 8 : (i + 1) / 2;  // 0 1 7 2 6 3 5 4
  float a = 0.785398163 * float(k);
  gl_Position = u_light_matrix * vec4(c + 1.05 * r * (cos(a) * right + sin(a) * up), 1.0);
}
