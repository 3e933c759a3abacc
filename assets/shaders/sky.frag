#version 330 core
// The sky cubemap (sRGB-decoded), a sun disc with a glow, gamma 2.2 out. No tone mapping:
// the sky shows as painted, and its horizon is the fog colour of the lit shaders.
in vec2 v_ndc;
uniform mat4 u_inv_view_proj;  // of the view without its translation
uniform samplerCube u_sky;
uniform vec3 u_sun_dir;
out vec4 o_color;
void main() {
  vec4 p = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(p.xyz / p.w);
  vec3 c = texture(u_sky, dir).rgb;
  float s = max(dot(dir, u_sun_dir), 0.0);
  c += vec3(1.0, 0.95, 0.85) * (0.35 * pow(s, 60.0) + 4.0 * smoothstep(0.9993, 0.9996, s));
  o_color = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
