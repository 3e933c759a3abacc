#version 330 core
// Far balloons: the egg (balloon_egg.glsl) ray-cast through the impostor quad, shaded like the
// mesh balloons (balloon_shading.glsl; the sun's shadow from one PCF tap), with the hit's true depth written so impostors and
// meshes hide one another correctly. Pixels whose ray misses the egg are discarded.
#include "balloon_shading.glsl"
#include "balloon_egg.glsl"
in vec3 v_world;
in vec3 v_local;
flat in vec3 v_local_eye;
flat in vec3 v_color;
flat in mat3 v_rotation;
uniform mat4 u_view_proj;
uniform float u_alpha;  // 1; less for a ghost drawn over another scene
out vec4 o_color;

void main() {
  vec3 n_local;
  // The ray from the eye through this pixel's point on the quad: t = 1 at the quad, and the
  // same t in the world as in the balloon's frame.
  float t = egg_hit(v_local_eye, v_local - v_local_eye, n_local);
  if (t < 0.0) discard;
  vec3 world = u_camera_pos + t * (v_world - u_camera_pos);
  vec4 clip = u_view_proj * vec4(world, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
  vec3 p_local = v_local_eye + t * (v_local - v_local_eye);
  vec3 n = normalize(v_rotation * n_local);
  o_color = shade_balloon(world, n, v_color, p_local.y, sun_visibility_one_tap(world, n), u_alpha);
}
