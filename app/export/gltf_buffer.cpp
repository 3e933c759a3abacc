#include "export/gltf_buffer.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace lahaut::exporter {

GltfBuffer::GltfBuffer(tinygltf::Model& model) : m_(model) {
  if (m_.buffers.empty()) m_.buffers.emplace_back();
}

int GltfBuffer::view(const void* data, size_t size, Target target) {
  std::vector<unsigned char>& b = m_.buffers[0].data;
  b.resize((b.size() + 3) & ~size_t{3}, 0);  // every view starts 4-byte aligned
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = b.size();
  v.byteLength = size;
  if (target != Target::kNone) v.target = static_cast<int>(target);
  const auto* p = static_cast<const unsigned char*>(data);
  b.insert(b.end(), p, p + size);
  m_.bufferViews.push_back(std::move(v));
  return static_cast<int>(m_.bufferViews.size()) - 1;
}

int GltfBuffer::accessor(int view, int component, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m_.accessors.push_back(std::move(a));
  return static_cast<int>(m_.accessors.size()) - 1;
}

int GltfBuffer::vec3(const std::vector<glm::vec3>& v, Target target, bool min_max) {
  const int a = accessor(view(v.data(), v.size() * sizeof(glm::vec3), target), TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TYPE_VEC3, v.size());
  if (min_max && !v.empty()) {
    glm::vec3 lo = v[0], hi = v[0];
    for (const glm::vec3& p : v) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    m_.accessors[a].minValues = {lo.x, lo.y, lo.z};
    m_.accessors[a].maxValues = {hi.x, hi.y, hi.z};
  }
  return a;
}

int GltfBuffer::vec2(const std::vector<glm::vec2>& v, Target target) {
  return accessor(view(v.data(), v.size() * sizeof(glm::vec2), target), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_VEC2, v.size());
}

int GltfBuffer::vec4(const std::vector<glm::vec4>& v, Target target) {
  return accessor(view(v.data(), v.size() * sizeof(glm::vec4), target), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_VEC4, v.size());
}

int GltfBuffer::quat(const std::vector<glm::quat>& q) {
  std::vector<float> xyzw;
  xyzw.reserve(q.size() * 4);
  for (const glm::quat& r : q) xyzw.insert(xyzw.end(), {r.x, r.y, r.z, r.w});
  return accessor(view(xyzw.data(), xyzw.size() * sizeof(float), Target::kNone), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_VEC4, q.size());
}

int GltfBuffer::scalars(const std::vector<float>& v, bool min_max) {
  const int a = accessor(view(v.data(), v.size() * sizeof(float), Target::kNone), TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TYPE_SCALAR, v.size());
  if (min_max && !v.empty()) {
    m_.accessors[a].minValues = {*std::min_element(v.begin(), v.end())};
    m_.accessors[a].maxValues = {*std::max_element(v.begin(), v.end())};
  }
  return a;
}

int GltfBuffer::indices(const std::vector<uint32_t>& v) {
  const uint32_t top = v.empty() ? 0 : *std::max_element(v.begin(), v.end());
  if (top < std::numeric_limits<uint16_t>::max()) {
    std::vector<uint16_t> s(v.begin(), v.end());
    return accessor(view(s.data(), s.size() * sizeof(uint16_t), Target::kIndices),
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, s.size());
  }
  return accessor(view(v.data(), v.size() * sizeof(uint32_t), Target::kIndices), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                  TINYGLTF_TYPE_SCALAR, v.size());
}

int GltfBuffer::joints(const std::vector<uint16_t>& v4) {
  return accessor(view(v4.data(), v4.size() * sizeof(uint16_t), Target::kVertices),
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, v4.size() / 4);
}

int GltfBuffer::mat4(const std::vector<float>& m16) {
  return accessor(view(m16.data(), m16.size() * sizeof(float), Target::kNone), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_MAT4, m16.size() / 16);
}

int GltfBuffer::bytes(const std::vector<unsigned char>& data) { return view(data.data(), data.size(), Target::kNone); }

}  // namespace lahaut::exporter
