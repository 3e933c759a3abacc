// Shared by the lit shaders (included after #version): sun + sky light, the sun's PCF shadow
// lookup, distance fog towards the horizon colour, hue-keeping tone mapping and gamma 2.2 output.
// Lighting is linear; textures are sRGB-decoded by the GPU.
uniform vec3 u_camera_pos;
uniform vec3 u_towards_sun;
uniform vec3 u_sun_color;
uniform vec3 u_sky_ambient;
uniform vec3 u_ground_ambient;
uniform mat4 u_light_matrix;
uniform sampler2DShadow u_shadow_map;
uniform int u_shadows_on;
uniform float u_shadow_texel;        // 1 / shadow-map size
uniform float u_shadow_world_texel;  // world size of a shadow-map texel
uniform float u_shadow_softness;     // PCF tap spacing, in texels
uniform vec3 u_fog_color;            // display-linear (the sky's horizon)
uniform float u_fog_density;
uniform float u_exposure;

// 1 lit, 0 in the sun's shadow; 3x3 taps of hardware 2x2 PCF.
// Where world_pos falls in the sun's shadow map (xy) and its depth there (z); false outside it.
bool sun_shadow_coord(vec3 world_pos, vec3 n, out vec3 c) {
  float ndl = clamp(dot(n, u_towards_sun), 0.0, 1.0);
  // Normal offset: grazing surfaces move further off themselves to avoid acne.
  vec3 p = world_pos + n * u_shadow_world_texel * (1.0 + 2.0 * (1.0 - ndl));
  vec4 ls = u_light_matrix * vec4(p, 1.0);
  c = ls.xyz / ls.w * 0.5 + 0.5;
  return !(c.x <= 0.0 || c.x >= 1.0 || c.y <= 0.0 || c.y >= 1.0 || c.z >= 1.0);
}

float sun_visibility(vec3 world_pos, vec3 n) {
  vec3 c;
  if (u_shadows_on == 0 || !sun_shadow_coord(world_pos, n, c)) return 1.0;
  vec2 tap = vec2(u_shadow_texel * u_shadow_softness);
  float sum = 0.0;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y) sum += texture(u_shadow_map, vec3(c.xy + vec2(x, y) * tap, c.z - 0.0004));
  return sum / 9.0;
}

vec3 sky_light(vec3 n) { return mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * n.y); }

// Tone mapping on the brightest channel, so a lit red balloon stays red instead of turning
// pink; what passes 1 (highlights) drifts towards white.
vec3 tone_map(vec3 x) {
  float m = max(max(x.r, x.g), max(x.b, 1e-5));
  float t = m < 0.6 ? m : 0.6 + 0.4 * (1.0 - exp(-(m - 0.6) / 0.4));  // linear, then a soft shoulder
  vec3 c = x * (t / m);
  float over = max(m - 1.0, 0.0);
  return mix(c, vec3(t), clamp(over / (over + 5.0), 0.0, 0.5));
}

vec4 finish(vec3 linear, vec3 world_pos, float alpha) {
  vec3 c = tone_map(linear * u_exposure);
  float fog = 1.0 - exp(-length(world_pos - u_camera_pos) * u_fog_density);
  c = mix(c, u_fog_color, clamp(fog, 0.0, 1.0));
  return vec4(pow(c, vec3(1.0 / 2.2)), alpha);
}
