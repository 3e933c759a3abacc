#version 330 core
// Smoke and flame particles: one camera-facing quad per instance, its 4 corners (a triangle
// strip) made from gl_VertexID along the camera's right and up.
layout(location = 0) in vec4 a_position_size;  // xyz world, w side
layout(location = 1) in vec4 a_color;          // linear rgb, alpha
layout(location = 2) in float a_glow;          // 0 smoke, 1 flame
uniform mat4 u_view_proj;
uniform vec3 u_camera_right;
uniform vec3 u_camera_up;
out vec2 v_corner;  // -1..1 across the quad
out vec4 v_color;
out float v_glow;
out vec3 v_world;
void main() {
  vec2 c = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, (gl_VertexID & 2) == 0 ? -1.0 : 1.0);
  vec3 w = a_position_size.xyz + 0.5 * a_position_size.w * (c.x * u_camera_right + c.y * u_camera_up);
  v_corner = c;
  v_color = a_color;
  v_glow = a_glow;
  v_world = w;
  gl_Position = u_view_proj * vec4(w, 1.0);
}
