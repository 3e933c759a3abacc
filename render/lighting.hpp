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
};

}  // namespace lahaut::render
