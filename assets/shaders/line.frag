#version 330 core
// Strings: thin and pale, fogged like everything else.
#include "common.glsl"
in vec3 v_world;
uniform vec3 u_color;
uniform float u_alpha;
out vec4 o_color;
void main() { o_color = finish(u_color, v_world, u_alpha); }
