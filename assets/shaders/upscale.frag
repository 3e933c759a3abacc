#version 330 core
// The scene drawn at a lower resolution, stretched (the texture filters linearly). Its pixels
// are already display-encoded: copied as they are.
in vec2 v_uv;
uniform sampler2D u_image;
out vec4 o_color;
void main() { o_color = vec4(texture(u_image, v_uv).rgb, 1.0); }
