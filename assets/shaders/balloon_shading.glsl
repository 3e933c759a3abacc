// Latex balloon shading, shared by the mesh balloons (balloon.frag) and the impostors
// (impostor.frag) so the two levels of detail light alike: wrapped diffuse (light creeps round
// the terminator), the sun shining through the latex when backlit (brightest at the rim, where
// the view crosses the most latex: the film's canopy glows at its edges against the sun), a
// small bright specular highlight and a broad sheen, a soft Fresnel rim of sky. local_y: the
// height on the unit balloon (the neck and knot, below -1.25, are darker and matte); vis: the
// sun's visibility there.
#include "common.glsl"

uniform float u_latex;  // Lighting::latex_transmission: 1 the latex's rim glow, 0 the flat glow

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
  // The sun through the latex, for a balloon between the camera and the sun: light enters the
  // lit far side, crosses the gas and leaves through the membrane facing the camera, scattered
  // forward about the sun's direction (back). A thin membrane scatters in proportion to the latex
  // the view ray crosses, thickness / (n . v), saturating as 1 - exp(-tau / (n . v)): face on a
  // little dimmer than the flat 0.35 of before (0.27), up to 4.5 times that towards the rim and
  // deeper in colour there (the light is filtered by more latex: albedo^2 at the edge), so a
  // back-lit balloon glows at its edges. u_latex = 0: the flat glow of before. Front lit (the sun
  // behind the camera), back = 0 and nothing changes.
  // The latex's forward lobe is broader than the flat glow's (cos^2 against cos^4): a canopy
  // seen 30 degrees off the sun still glows.
  float forward = max(dot(-v, u_towards_sun), 0.0);
  float back = forward * forward;
  const float kTau = 0.25;
  float nv = max(dot(n, v), 0.0);
  vec3 latex = 1.2 * (1.0 - exp(-kTau / max(nv, 0.05))) * mix(albedo, vec3(1.0), nv);
  vec3 through = albedo * u_sun_color * mix(vec3(0.35 * back * back), back * latex, u_latex);
  vec3 h = normalize(v + u_towards_sun);
  float nh = max(dot(n, h), 0.0);
  float gloss = 1.0 - knot;
  vec3 spec = u_sun_color * (1.6 * pow(nh, 120.0) + 0.08 * pow(nh, 10.0)) * vis * gloss;
  float fresnel = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  vec3 rim = (albedo * 0.45 + u_sky_ambient * 0.3) * fresnel * gloss;
  return finish(diffuse + through + spec + rim, world, alpha);
}
