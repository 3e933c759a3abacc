// Lighting: the sun, the sky's ambient light and the camera exposure, shared by every pass.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace lahaut::render {

struct Lighting {
  glm::vec3 towards_sun = glm::normalize(glm::vec3(-0.45f, 0.82f, 0.50f));  // high, front left
  glm::vec3 sun_color{2.8f, 2.65f, 2.4f};                                  // linear, warm white
  glm::vec3 sky_ambient{0.42f, 0.55f, 0.80f};                              // light from above
  glm::vec3 ground_ambient{0.20f, 0.22f, 0.14f};                           // bounce from the lawn
  float exposure = 1.0f;
  float fog_density = 0.0035f;  // per scene unit; distant ground fades into the horizon
  float shadow_softness = 0.06f;  // PCF tap spacing, world units (at least 1.5 shadow-map texels)
  // The sun through the balloons' latex (balloon_shading.glsl): 1 lets a balloon between the
  // camera and the sun glow most at its rim, where the view crosses the most latex; 0 leaves the
  // flat glow of before (`lahaut render --no-latex`, for comparisons).
  float latex_transmission = 1.0f;
};

}  // namespace lahaut::render
