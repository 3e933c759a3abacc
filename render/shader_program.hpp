// ShaderProgram: a vertex + fragment program compiled from files in assets/shaders. A line
// `#include "file.glsl"` is replaced by that file (shared lighting, shadow and tone-mapping code).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <filesystem>
#include <string>
#include <unordered_map>

namespace lahaut::render {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Throws RenderError naming the file and the first line of the compiler's log.
  ShaderProgram(const std::filesystem::path& vertex, const std::filesystem::path& fragment);
  // Loads <asset_dir>/shaders/<name>.vert and .frag.
  static ShaderProgram from_assets(const std::string& vertex_name, const std::string& fragment_name);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  unsigned id() const { return program_; }
  int location(const char* name) const;  // -1 when the uniform is absent (optimised out)

  void set(const char* name, int v) const;
  void set(const char* name, float v) const;
  void set(const char* name, const glm::vec2& v) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, const glm::vec4& v) const;
  void set(const char* name, const glm::mat4& v) const;
  void set_array(const char* name, const float* values, int count) const;

 private:
  unsigned program_ = 0;
  mutable std::unordered_map<std::string, int> locations_;
};

}  // namespace lahaut::render
