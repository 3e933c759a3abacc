#include "render/camera.hpp"
#include "render/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vector_relational.hpp>

namespace lahaut::render {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glm::vec3 direction(float yaw_deg, float pitch_deg) {
  const float yaw = glm::radians(yaw_deg), pitch = glm::radians(pitch_deg);
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

}  // namespace

glm::mat4 Camera::view() const {
  glm::vec3 u = up;
  if (glm::length(glm::cross(glm::normalize(target - eye), u)) < 1e-4f) u = {0.0f, 0.0f, -1.0f};
  return glm::lookAt(eye, target, u);
}

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

void Bounds::add(const glm::vec3& p) {
  if (!finite(p)) return;
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

void Bounds::add(const Bounds& b) {
  if (b.empty) return;
  add(b.min);
  add(b.max);
}

Bounds house_bounds(const WorldSnapshot& s) {
  Bounds b;
  const glm::vec3 half{s.house_size.x * 0.5f + 0.3f, 0.0f, s.house_size.z * 0.5f + 0.3f};
  const glm::vec3 p = finite(s.house_position) ? s.house_position : glm::vec3(0.0f);
  b.add(p + glm::vec3(-half.x, 0.0f, -half.z));
  // Roof ridge about 1 above the walls (the generated house: walls 2.4, ridge 3.4, porch to z 2.4).
  b.add(p + glm::vec3(half.x, s.house_size.y + 1.0f, half.z + 0.6f));
  return b;
}

Bounds canopy_bounds(const WorldSnapshot& s) {
  std::vector<float> xs[3];
  float r_max = 0.0f;
  for (const BalloonView& v : s.balloons) {
    if (!v.attached || !finite(v.position) || !std::isfinite(v.radius)) continue;
    for (int k = 0; k < 3; ++k) xs[k].push_back(v.position[k]);
    r_max = std::max(r_max, v.radius);
  }
  Bounds b;
  if (xs[0].empty()) return b;
  glm::vec3 lo(0.0f), hi(0.0f);
  for (int k = 0; k < 3; ++k) {
    std::sort(xs[k].begin(), xs[k].end());
    const size_t n = xs[k].size();
    const size_t cut = n >= 50 ? n / 50 : 0;
    lo[k] = xs[k][cut];
    hi[k] = xs[k][n - 1 - cut];
  }
  b.add(lo - glm::vec3(r_max));
  b.add(hi + glm::vec3(r_max));
  return b;
}

const std::vector<std::string>& camera_preset_names() {
  static const std::vector<std::string> names{"default", "front", "side", "top", "follow", "back", "backlit"};
  return names;
}

Camera orbit_camera(const glm::vec3& target, float yaw_deg, float pitch_deg, float distance, float fov_y_deg) {
  Camera c;
  c.target = target;
  c.eye = target + distance * direction(yaw_deg, pitch_deg);
  c.fov_y_deg = fov_y_deg;
  return c;
}

Camera fit_camera(const std::vector<Sphere>& spheres, const glm::vec3& target, float yaw_deg, float pitch_deg,
                  float aspect, float margin, float fov_y_deg) {
  const glm::vec3 d = direction(yaw_deg, pitch_deg);  // from the target towards the eye
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  if (std::abs(d.y) > 0.999f) up = {0.0f, 0.0f, -1.0f};
  const glm::vec3 right = glm::normalize(glm::cross(-d, up));
  const glm::vec3 cam_up = glm::cross(right, -d);
  const float tv = std::tan(glm::radians(fov_y_deg) * 0.5f) * (1.0f - 2.0f * margin);
  const float th = tv * aspect;
  // A point c (relative to the target) has depth D - c.d, so it fits when
  // |c.right| <= th (D - c.d) and |c.up| <= tv (D - c.d); a sphere widens |c.right| by its radius.
  float distance = 1.0f;
  for (const Sphere& s : spheres) {
    const glm::vec3 c = s.centre - target;
    distance = std::max(distance, (std::abs(glm::dot(c, right)) + s.radius) / th + glm::dot(c, d) + s.radius);
    distance = std::max(distance, (std::abs(glm::dot(c, cam_up)) + s.radius) / tv + glm::dot(c, d) + s.radius);
  }
  Camera cam;
  cam.target = target;
  cam.eye = target + distance * d;
  cam.up = up;
  cam.fov_y_deg = fov_y_deg;
  cam.near_plane = std::max(0.05f, distance * 0.01f);
  cam.far_plane = distance * 4.0f + 600.0f;
  return cam;
}

Camera fit_camera(const Bounds& bounds, const glm::vec3& target, float yaw_deg, float pitch_deg, float aspect,
                  float margin, float fov_y_deg) {
  std::vector<Sphere> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({{(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                        (i & 4) ? bounds.max.z : bounds.min.z},
                       0.0f});
  return fit_camera(corners, target, yaw_deg, pitch_deg, aspect, margin, fov_y_deg);
}

std::vector<Sphere> framing_spheres(const WorldSnapshot& s) {
  std::vector<Sphere> out;
  const Bounds house = house_bounds(s);
  for (int i = 0; i < 8; ++i)
    out.push_back({{(i & 1) ? house.max.x : house.min.x, (i & 2) ? house.max.y : house.min.y,
                    (i & 4) ? house.max.z : house.min.z},
                   0.0f});
  const Bounds canopy = canopy_bounds(s);
  if (canopy.empty) return out;
  for (const BalloonView& v : s.balloons) {
    if (!v.attached || !finite(v.position) || !std::isfinite(v.radius)) continue;
    const glm::vec3 p = v.position;
    if (glm::any(glm::lessThan(p, canopy.min)) || glm::any(glm::greaterThan(p, canopy.max))) continue;
    out.push_back({p, v.radius});
  }
  return out;
}

static glm::vec3 centre_of(const std::vector<Sphere>& spheres) {
  Bounds b;
  for (const Sphere& s : spheres) {
    b.add(s.centre - glm::vec3(s.radius));
    b.add(s.centre + glm::vec3(s.radius));
  }
  return b.centre();
}

std::optional<Camera> camera_preset(std::string_view name, const WorldSnapshot& s, float aspect) {
  const std::vector<Sphere> all = framing_spheres(s);
  const glm::vec3 centre = centre_of(all);
  if (name == "default") {
    // Three-quarter view from the front right, from a little below: looking up at the house in
    // the lower half and the canopy above it filling the top half.
    return fit_camera(all, centre, 35.0f, -8.0f, aspect, 0.04f);
  }
  if (name == "front") return fit_camera(all, centre, 0.0f, 0.0f, aspect);
  if (name == "side") return fit_camera(all, centre, 90.0f, 0.0f, aspect);
  if (name == "top") return fit_camera(all, centre, 0.0f, 89.9f, aspect);
  if (name == "follow") {
    // Behind and to the left, a little above, close on the house (the exhaust pipes are at the
    // back) with the lower canopy; the target rides with the house as it rises.
    const Bounds house = house_bounds(s);
    std::vector<Sphere> framed;
    for (int i = 0; i < 8; ++i)
      framed.push_back({{(i & 1) ? house.max.x : house.min.x, (i & 2) ? house.max.y : house.min.y,
                         (i & 4) ? house.max.z : house.min.z},
                        0.0f});
    framed.push_back({house.centre() + glm::vec3(0.0f, s.house_size.y * 2.0f, 0.0f), s.house_size.x * 0.5f});
    return fit_camera(framed, centre_of(framed), 215.0f, 10.0f, aspect, 0.08f);
  }
  if (name == "back") {
    // Close on the back wall's exhaust pipes, from behind and a little to the right and above:
    // their smoke and flames against the wall and the sky.
    const glm::vec3 target = s.house_position + glm::vec3(0.0f, 0.7f, -0.5f * s.house_size.z - 1.0f);
    return orbit_camera(target, 222.0f, 10.0f, 5.5f);
  }
  if (name == "backlit") {
    // Looking up at the canopy against the sun (the default Lighting's): from the side away from
    // it and from below, so the sun is about 30 degrees above the line of sight and the balloons
    // are lit from behind (their latex glows at the rims, balloon_shading.glsl).
    const glm::vec3 sun = Lighting{}.towards_sun;
    const float sun_yaw = glm::degrees(std::atan2(sun.x, sun.z));
    return fit_camera(all, centre, sun_yaw + 180.0f, -20.0f, aspect, 0.04f);
  }
  return std::nullopt;
}

std::optional<glm::vec3> project_to_pixel(const Camera& camera, int width, int height, const glm::vec3& world) {
  const glm::vec4 clip =
      camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view() * glm::vec4(world, 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return glm::vec3((ndc.x * 0.5f + 0.5f) * width, (0.5f - ndc.y * 0.5f) * height, ndc.z * 0.5f + 0.5f);
}

}  // namespace lahaut::render
