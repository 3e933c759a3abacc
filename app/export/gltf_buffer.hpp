// GltfBuffer: a tinygltf::Model being filled with one binary buffer: typed arrays appended as
// 4-byte-aligned buffer views with their accessors (min and max where glTF wants them: vertex
// positions and animation times), so the scene code states what it adds, not how it is packed.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace lahaut::exporter {

class GltfBuffer {
 public:
  explicit GltfBuffer(tinygltf::Model& model);

  enum class Target { kNone = 0, kVertices = 34962, kIndices = 34963 };

  // Each returns the accessor's index.
  int vec3(const std::vector<glm::vec3>& v, Target target, bool min_max);
  int vec2(const std::vector<glm::vec2>& v, Target target);
  int quat(const std::vector<glm::quat>& q);  // x, y, z, w as glTF stores rotations
  int scalars(const std::vector<float>& v, bool min_max);
  int indices(const std::vector<uint32_t>& v);  // unsigned short where every index fits
  int joints(const std::vector<uint16_t>& v4);  // JOINTS_0: four per vertex
  int vec4(const std::vector<glm::vec4>& v, Target target);
  int mat4(const std::vector<float>& column_major16);
  // A buffer view holding bytes as they are (an embedded PNG or JPEG).
  int bytes(const std::vector<unsigned char>& data);

 private:
  int view(const void* data, size_t size, Target target);
  int accessor(int view, int component, int type, size_t count);
  tinygltf::Model& m_;
};

}  // namespace lahaut::exporter
