#version 330 core
// Far balloons as impostors: per instance the balloons' model matrix (position, orientation,
// uniform radius) and colour, drawn as one camera-facing quad (4 corners of a triangle strip
// from gl_VertexID) that covers the silhouette of the balloon's bounding sphere. The fragment
// shader ray-casts the egg in the balloon's own frame: it gets the eye there and the quad's
// points there (an affine map, so they interpolate exactly).
layout(location = 3) in mat4 a_model;
layout(location = 7) in vec4 a_color;
uniform mat4 u_view_proj;
uniform vec3 u_camera_pos;
uniform vec3 u_camera_up;
out vec3 v_world;               // the quad's point
out vec3 v_local;               // the same, in the unit balloon's frame
flat out vec3 v_local_eye;      // the eye, in the unit balloon's frame
flat out vec3 v_color;
flat out mat3 v_rotation;       // balloon frame -> world (no scale)

// The egg (balloon.obj without its knot) spans y in [-1.45, 1]: its bounding sphere is centred
// at y = -0.225 with radius 1.225.
const vec3 kCentre = vec3(0.0, -0.225, 0.0);
const float kRadius = 1.225;

void main() {
  float r = length(a_model[0].xyz);
  mat3 rot = mat3(a_model) / r;
  vec3 c = (a_model * vec4(kCentre, 1.0)).xyz;
  vec3 to_c = c - u_camera_pos;
  float d = max(length(to_c), 1e-4);
  vec3 forward = to_c / d;
  vec3 right = normalize(cross(forward, u_camera_up));
  vec3 up = cross(right, forward);
  // The silhouette cone's radius in the plane through the centre, a little margin.
  float R = kRadius * r;
  float half_side = 1.02 * R * d / sqrt(max(d * d - R * R, 1e-6 * d * d));
  vec2 corner = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, (gl_VertexID & 2) == 0 ? -1.0 : 1.0);
  vec3 w = c + half_side * (corner.x * right + corner.y * up);
  v_world = w;
  v_local = transpose(rot) * (w - a_model[3].xyz) / r;
  v_local_eye = transpose(rot) * (u_camera_pos - a_model[3].xyz) / r;
  v_color = a_color.rgb;
  v_rotation = rot;
  gl_Position = u_view_proj * vec4(w, 1.0);
}
