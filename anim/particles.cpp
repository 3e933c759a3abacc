#include "anim/particles.hpp"

#include <algorithm>

namespace lahaut::anim {

void BillboardSorter::sort_back_to_front(std::span<const Billboard> in, const glm::vec3& eye,
                                         std::vector<Billboard>& out) {
  keys_.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const glm::vec3 d = in[i].position - eye;
    keys_[i] = {-(d.x * d.x + d.y * d.y + d.z * d.z), static_cast<uint32_t>(i)};
  }
  std::sort(keys_.begin(), keys_.end());
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = in[keys_[i].second];
}

void BillboardSorter::sort_back_to_front(std::vector<Billboard>& particles, const glm::vec3& eye) {
  tmp_.assign(particles.begin(), particles.end());
  sort_back_to_front(tmp_, eye, particles);
}

}  // namespace lahaut::anim
