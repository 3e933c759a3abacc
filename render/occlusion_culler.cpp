#include "render/occlusion_culler.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <limits>

namespace lahaut::render {

namespace {

// Half a pixel's diagonal, a little over: every ray through a pixel passes within this many
// pixels of the ray through its centre.
constexpr float kHalfDiagonal = 0.7072f;

glm::vec3 orthonormal_up(const glm::vec3& forward, const glm::vec3& up_hint) {
  glm::vec3 up = up_hint - glm::dot(up_hint, forward) * forward;
  if (glm::length(up) < 1e-4f) up = std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  up -= glm::dot(up, forward) * forward;
  return glm::normalize(up);
}

// The range of x / z over a disc of centre (x, z) and radius r with z > r (its tangents from the
// origin), times f, offset by c.
void tangent_range(float x, float z, float r, float f, float c, float& lo, float& hi) {
  const float root = std::sqrt(std::max(0.0f, x * x + z * z - r * r));
  const float denom = z * z - r * r;
  lo = c + f * (x * z - r * root) / denom;
  hi = c + f * (x * z + r * root) / denom;
}

}  // namespace

OcclusionView perspective_occlusion_view(const glm::vec3& eye, const glm::vec3& forward, const glm::vec3& up,
                                         float fov_y_deg, float near_plane, int width, int height) {
  OcclusionView v;
  v.origin = eye;
  v.forward = glm::normalize(forward);
  v.up = orthonormal_up(v.forward, up);
  v.right = glm::cross(v.forward, v.up);
  v.perspective = true;
  v.width = std::max(1, width);
  v.height = std::max(1, height);
  v.scale = static_cast<float>(v.height) / (2.0f * std::tan(glm::radians(fov_y_deg) * 0.5f));
  v.near_plane = near_plane;
  return v;
}

OcclusionView parallel_occlusion_view(const glm::vec3& towards_light, int size) {
  OcclusionView v;
  v.forward = -glm::normalize(towards_light);
  v.up = orthonormal_up(v.forward, glm::vec3(0, 1, 0));
  v.right = glm::cross(v.forward, v.up);
  v.perspective = false;
  v.width = v.height = std::max(1, size);
  return v;
}

bool OcclusionCuller::project(const OcclusionView& v, const OcclusionSphere& s, Projected& p) const {
  const glm::vec3 q = s.centre - v.origin;
  const float x = glm::dot(q, v.right), y = glm::dot(q, v.up), z = glm::dot(q, v.forward);
  if (!v.perspective) {
    p = {x * v.scale, y * v.scale, s.radius * v.scale, z, z - s.radius, 1.0f / v.scale};
    return true;
  }
  if (z - s.radius <= v.near_plane) return false;  // crosses the near plane (or is behind the eye)
  const float d = glm::length(q);
  p = {0.5f * v.width + v.scale * x / z, 0.5f * v.height + v.scale * y / z, s.radius * v.scale / d, d,
       d - s.radius, d / v.scale};
  return true;
}

bool OcclusionCuller::box_hidden(float x0, float x1, float y0, float y1, float near_depth) const {
  const OcclusionView& v = view_;
  if (x1 < 0.0f || y1 < 0.0f || x0 >= v.width || y0 >= v.height) return true;  // outside the view
  const int i0 = std::max(0, static_cast<int>(std::floor(x0))), i1 = std::min(v.width - 1, static_cast<int>(x1));
  const int j0 = std::max(0, static_cast<int>(std::floor(y0))), j1 = std::min(v.height - 1, static_cast<int>(y1));
  for (int j = j0; j <= j1; ++j) {
    const float* row = depth_.data() + static_cast<size_t>(j) * v.width;
    for (int i = i0; i <= i1; ++i)
      if (!(row[i] < near_depth)) return false;
  }
  return true;
}

bool OcclusionCuller::hidden(const OcclusionSphere& b) const {
  const OcclusionView& v = view_;
  Projected p;
  if (!project(v, b, p)) return false;
  // The pixels the silhouette can touch: exact tangents in perspective (a sphere's image is not a
  // disc off the axis), the disc's box in parallel.
  if (!v.perspective) return box_hidden(p.x - p.radius_px, p.x + p.radius_px, p.y - p.radius_px, p.y + p.radius_px, p.near_depth);
  const glm::vec3 q = b.centre - v.origin;
  const float z = glm::dot(q, v.forward);
  float x0, x1, y0, y1;
  tangent_range(glm::dot(q, v.right), z, b.radius, v.scale, 0.5f * v.width, x0, x1);
  tangent_range(glm::dot(q, v.up), z, b.radius, v.scale, 0.5f * v.height, y0, y1);
  return box_hidden(x0, x1, y0, y1, p.near_depth);
}

bool OcclusionCuller::segment_hidden(const glm::vec3& a, const glm::vec3& b) const {
  const OcclusionView& v = view_;
  if (depth_.empty() || !v.perspective) return false;
  const auto to_buffer = [&](const glm::vec3& p, glm::vec2& out) {
    const glm::vec3 q = p - v.origin;
    const float z = glm::dot(q, v.forward);
    if (!(z > v.near_plane)) return false;
    out = {0.5f * v.width + v.scale * glm::dot(q, v.right) / z, 0.5f * v.height + v.scale * glm::dot(q, v.up) / z};
    return true;
  };
  glm::vec2 pa, pb;
  if (!to_buffer(a, pa) || !to_buffer(b, pb)) return false;
  // In pieces of at most 8 pixels on screen, each within its box widened by the line's reach,
  // behind its nearest point (the eye's distance to the piece).
  constexpr float kReach = 1.5f;
  const int pieces = std::clamp(static_cast<int>(glm::length(pb - pa) / 8.0f) + 1, 1, 256);
  for (int k = 0; k < pieces; ++k) {
    const float t0 = static_cast<float>(k) / pieces, t1 = static_cast<float>(k + 1) / pieces;
    const glm::vec3 p0 = glm::mix(a, b, t0), p1 = glm::mix(a, b, t1);
    const glm::vec2 s0 = glm::mix(pa, pb, t0), s1 = glm::mix(pa, pb, t1);  // a line's image is a line
    const glm::vec3 e = p1 - p0;
    const float along = glm::dot(e, e) > 0.0f ? std::clamp(glm::dot(v.origin - p0, e) / glm::dot(e, e), 0.0f, 1.0f) : 0.0f;
    const float nearest = glm::length(p0 + along * e - v.origin);
    if (!box_hidden(std::min(s0.x, s1.x) - kReach, std::max(s0.x, s1.x) + kReach, std::min(s0.y, s1.y) - kReach,
                    std::max(s0.y, s1.y) + kReach, nearest))
      return false;
  }
  return true;
}

void OcclusionCuller::write(const OcclusionSphere& s) {
  const OcclusionView& v = view_;
  Projected p;
  if (!project(v, s, p) || p.radius_px <= kHalfDiagonal) return;
  // A pixel is covered when every ray through it passes within the radius of the centre: its
  // centre within radius_px - kHalfDiagonal of the centre's image (an image's distances are never
  // shorter than the angles they span, times the focal length). Its depth: the front surface's
  // farthest over those rays.
  const float reach = p.radius_px - kHalfDiagonal;
  const int i0 = std::max(0, static_cast<int>(std::ceil(p.x - reach - 0.5f)));
  const int i1 = std::min(v.width - 1, static_cast<int>(std::floor(p.x + reach - 0.5f)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(p.y - reach - 0.5f)));
  const int j1 = std::min(v.height - 1, static_cast<int>(std::floor(p.y + reach - 0.5f)));
  const float r2 = s.radius * s.radius;
  for (int j = j0; j <= j1; ++j) {
    float* row = depth_.data() + static_cast<size_t>(j) * v.width;
    const float dy = (static_cast<float>(j) + 0.5f) - p.y;
    for (int i = i0; i <= i1; ++i) {
      const float dx = (static_cast<float>(i) + 0.5f) - p.x;
      const float off = std::sqrt(dx * dx + dy * dy) + kHalfDiagonal;
      if (off >= p.radius_px) continue;
      const float h = off * p.metres_per_pixel;
      const float front = s.flat ? p.depth : p.depth - std::sqrt(std::max(0.0f, r2 - h * h));
      row[i] = std::min(row[i], front);
    }
  }
}

int OcclusionCuller::cull(OcclusionView v, const std::vector<OcclusionSphere>& inner,
                          const std::vector<OcclusionSphere>& bound, std::vector<uint8_t>& visible) {
  const size_t n = std::min(inner.size(), bound.size());
  visible.assign(n, 1);
  depth_.clear();
  if (n == 0) return 0;
  if (!v.perspective) {  // fit: the buffer spans the spheres' bounds in the light's plane
    float lo_x = std::numeric_limits<float>::max(), lo_y = lo_x, lo_z = lo_x, span = 1e-3f;
    float hi_x = -lo_x, hi_y = -lo_x;
    for (size_t i = 0; i < n; ++i) {
      const glm::vec3& c = bound[i].centre;
      const float r = bound[i].radius, x = glm::dot(c, v.right), y = glm::dot(c, v.up), z = glm::dot(c, v.forward);
      lo_x = std::min(lo_x, x - r);
      hi_x = std::max(hi_x, x + r);
      lo_y = std::min(lo_y, y - r);
      hi_y = std::max(hi_y, y + r);
      lo_z = std::min(lo_z, z - r);
    }
    span = std::max({span, hi_x - lo_x, hi_y - lo_y});
    v.origin = lo_x * v.right + lo_y * v.up + (lo_z - 1.0f) * v.forward;
    v.scale = static_cast<float>(v.width) / span;
  }
  view_ = v;
  depth_.assign(static_cast<size_t>(v.width) * v.height, std::numeric_limits<float>::infinity());
  order_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 q = inner[i].centre - v.origin;
    order_[i] = {v.perspective ? glm::length(q) : glm::dot(q, v.forward), static_cast<int>(i)};
  }
  std::sort(order_.begin(), order_.end(), [](const Item& a, const Item& b) { return a.depth < b.depth; });
  int hidden_count = 0;
  for (const Item& it : order_) {
    if (hidden(bound[it.index])) {
      visible[it.index] = 0;
      ++hidden_count;
      continue;
    }
    write(inner[it.index]);
  }
  return hidden_count;
}

}  // namespace lahaut::render
