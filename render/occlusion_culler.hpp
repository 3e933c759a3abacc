// OcclusionCuller: finds the spheres that other spheres hide completely, on the CPU, so a dense
// canopy draws only its outer layers (to the camera, and to the sun for the shadow map). A coarse
// depth buffer is filled front to back: each object first tests its bounding sphere against the
// buffer (hidden when every pixel its silhouette can touch already holds something nearer than
// its nearest point), and if it is visible writes its inner sphere (a sphere it contains) into the
// pixels that sphere covers whole, with the farthest depth its front surface has in each. Every
// step errs on the visible side, so culling changes no pixel of the picture. Pure: no GL.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace lahaut::render {

// The buffer's projection: perspective from an eye, or parallel along a direction (the sun).
struct OcclusionView {
  glm::vec3 origin{0.0f};  // the eye; parallel: any point (depth is measured along forward from it)
  glm::vec3 right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, -1};  // orthonormal; forward into the scene
  bool perspective = true;
  // Perspective: pixels per unit at depth 1 (the focal length in pixels); parallel: pixels per unit.
  float scale = 1.0f;
  float near_plane = 0.0f;  // perspective: what is nearer is clipped (never culled, never occludes)
  int width = 1, height = 1;
};

// A camera of vertical field of view fov_y_deg looking from eye along forward (up: roughly its
// up), drawn into a viewport of the aspect width / height: the buffer's size.
OcclusionView perspective_occlusion_view(const glm::vec3& eye, const glm::vec3& forward, const glm::vec3& up,
                                         float fov_y_deg, float near_plane, int width, int height);
// Parallel light travelling along -towards_light into a size x size buffer; cull() fits its span
// to the spheres it is given.
OcclusionView parallel_occlusion_view(const glm::vec3& towards_light, int size);

struct OcclusionSphere {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  // As an inner sphere: a disc facing the view at the centre's depth instead (what a flat
  // sprite facing the view draws, like the shadow pass's impostor octagons).
  bool flat = false;
};

class OcclusionCuller {
 public:
  // visible[i] = 0 where object i (its bounding sphere `bound[i]`, containing its inner sphere
  // `inner[i]`) is hidden by the others or lies outside the view, 1 otherwise. Returns how many
  // are hidden. A parallel view is first fitted to the spheres (its origin and the buffer's span).
  int cull(OcclusionView view, const std::vector<OcclusionSphere>& inner, const std::vector<OcclusionSphere>& bound,
           std::vector<uint8_t>& visible);
  // After cull(): whether the segment a-b, drawn as a line up to a buffer pixel wide, lies
  // wholly behind the visible spheres or outside the view (so the depth test would reject it).
  bool segment_hidden(const glm::vec3& a, const glm::vec3& b) const;

 private:
  struct Item {
    float depth;
    int index;
  };
  struct Projected {  // a sphere in buffer pixels
    float x, y, radius_px, depth, near_depth, metres_per_pixel;
  };
  bool project(const OcclusionView& v, const OcclusionSphere& s, Projected& p) const;
  // Every pixel touching the box x0..x1, y0..y1 holds something nearer than near_depth.
  bool box_hidden(float x0, float x1, float y0, float y1, float near_depth) const;
  bool hidden(const OcclusionSphere& bound) const;
  void write(const OcclusionSphere& inner);
  OcclusionView view_;
  std::vector<float> depth_;
  std::vector<Item> order_;
};

}  // namespace lahaut::render
