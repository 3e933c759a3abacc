#version 330 core
// Mesh balloons (the detailed and the low level of detail): balloon_shading.glsl.
#include "balloon_shading.glsl"
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
in float v_local_y;
uniform float u_alpha;  // 1; less for a ghost drawn over another scene
out vec4 o_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_camera_pos - v_world);
  if (dot(n, v) < 0.0 && !gl_FrontFacing) n = -n;
  o_color = shade_balloon(v_world, n, v_color, v_local_y, sun_visibility(v_world, n), u_alpha);
}
