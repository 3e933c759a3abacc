#version 330 core
// Balloons, instanced: per instance a model matrix (position, orientation, uniform radius)
// and a colour (a = 1 attached, 0 released).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 3) in mat4 a_model;
layout(location = 7) in vec4 a_color;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;
out float v_local_y;
void main() {
  vec4 w = a_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(a_model) * a_normal;
  v_color = a_color.rgb;
  v_local_y = a_position.y;
  gl_Position = u_view_proj * w;
}
