// Camera-facing billboards (smoke and flames) ready for one instanced draw, and a helper that
// orders them back to front for a camera (for plain alpha blending), reusing its buffers.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <utility>
#include <vector>

namespace lahaut::anim {

// One instance, 32 bytes: world position, side length, linear RGB and alpha (soft-edged in the
// shader).
struct Billboard {
  glm::vec3 position{0.0f};
  float size = 0.0f;
  glm::vec4 color{0.0f};
};
static_assert(sizeof(Billboard) == 32);

class BillboardSorter {
 public:
  // out = in ordered by decreasing distance to eye (ties keep their order).
  void sort_back_to_front(std::span<const Billboard> in, const glm::vec3& eye,
                          std::vector<Billboard>& out);
  // The same, in place.
  void sort_back_to_front(std::vector<Billboard>& particles, const glm::vec3& eye);

 private:
  std::vector<std::pair<float, uint32_t>> keys_;
  std::vector<Billboard> tmp_;
};

}  // namespace lahaut::anim
