// Latex balloon shading, shared by the mesh balloons (balloon.frag) and the impostors
// (impostor.frag) so the two levels of detail light alike: wrapped diffuse (light creeps round
// the terminator), sun shining through when backlit, a small bright specular highlight and a
// broad sheen, a soft Fresnel rim of sky. local_y: the height on the unit balloon (the neck
// and knot, below -1.25, are darker and matte); vis: the sun's visibility there.
#include "common.glsl"

// One hardware 2x2 PCF tap of the sun's shadow map (sun_visibility takes 9): for balloons a
// few pixels wide, where the softer edge cannot be seen and nine taps cost half the frame.
float sun_visibility_one_tap(vec3 world_pos, vec3 n) {
  vec3 c;
  if (u_shadows_on == 0 || !sun_shadow_coord(world_pos, n, c)) return 1.0;
  return texture(u_shadow_map, vec3(c.xy, c.z - 0.0004));
}

vec4 shade_balloon(vec3 world, vec3 n, vec3 color, float local_y, float vis, float alpha) {
  vec3 v = normalize(u_camera_pos - world);
  vec3 albedo = color;
  float knot = smoothstep(-1.25, -1.45, local_y);
  albedo *= mix(1.0, 0.7, knot);
  float ndl = dot(n, u_towards_sun);
  float wrap = max((ndl + 0.4) / 1.4, 0.0);
  vec3 diffuse = albedo * (sky_light(n) * 0.55 + u_sun_color * wrap * mix(0.25, 1.0, vis) * 0.85);
  float back = pow(max(dot(-v, u_towards_sun), 0.0), 4.0);
  vec3 through = albedo * u_sun_color * back * 0.35;
  vec3 h = normalize(v + u_towards_sun);
  float nh = max(dot(n, h), 0.0);
  float gloss = 1.0 - knot;
  vec3 spec = u_sun_color * (1.6 * pow(nh, 120.0) + 0.08 * pow(nh, 10.0)) * vis * gloss;
  float fresnel = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  vec3 rim = (albedo * 0.45 + u_sky_ambient * 0.3) * fresnel * gloss;
  return finish(diffuse + through + spec + rim, world, alpha);
}
