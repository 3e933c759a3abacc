#version 330 core
// Shadow pass for one mesh: depth only, from the sun.
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_light_matrix;
void main() { gl_Position = u_light_matrix * u_model * vec4(a_position, 1.0); }
