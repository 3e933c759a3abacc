#include "render/shader_program.hpp"

#include <epoxy/gl.h>

#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>
#include <utility>

#include "asset_io/asset_paths.hpp"
#include "render/render_error.hpp"

namespace lahaut::render {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw RenderError("cannot read shader " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Expands `#include "x"` lines (relative to the including file) one level deep at a time;
// a depth cap stops include cycles.
std::string preprocess(const fs::path& path, int depth = 0) {
  if (depth > 8) throw RenderError("shader includes nest too deep at " + path.string());
  std::istringstream in(read_text(path));
  std::string out, line;
  while (std::getline(in, line)) {
    const auto pos = line.find("#include");
    if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
      const auto a = line.find('"', pos), b = line.rfind('"');
      if (a == std::string::npos || b <= a) throw RenderError("bad #include line in shader " + path.string());
      out += preprocess(path.parent_path() / line.substr(a + 1, b - a - 1), depth + 1);
    } else {
      out += line;
    }
    out += '\n';
  }
  return out;
}

std::string first_line(const std::string& log) {
  const auto end = log.find('\n');
  return end == std::string::npos ? log : log.substr(0, end);
}

GLuint compile(GLenum type, const fs::path& path) {
  const std::string source = preprocess(path);
  const char* src = source.c_str();
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &src, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(len > 1 ? len : 1), '\0');
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    glDeleteShader(shader);
    throw RenderError("cannot compile shader " + path.string() + ": " + first_line(log));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const fs::path& vertex, const fs::path& fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  GLuint fs_id = 0;
  try {
    fs_id = compile(GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs_id);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs_id);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(program_, len, nullptr, log.data());
    glDeleteProgram(program_);
    program_ = 0;
    throw RenderError("cannot link shaders " + vertex.string() + " + " + fragment.string() + ": " + first_line(log));
  }
}

ShaderProgram ShaderProgram::from_assets(const std::string& vertex_name, const std::string& fragment_name) {
  const fs::path dir = assets::asset_dir() / "shaders";
  return ShaderProgram(dir / (vertex_name + ".vert"), dir / (fragment_name + ".frag"));
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& o) noexcept
    : program_(std::exchange(o.program_, 0)), locations_(std::move(o.locations_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
  if (this != &o) {
    if (program_ != 0) glDeleteProgram(program_);
    program_ = std::exchange(o.program_, 0);
    locations_ = std::move(o.locations_);
  }
  return *this;
}

void ShaderProgram::use() const { glUseProgram(program_); }

int ShaderProgram::location(const char* name) const {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const int loc = glGetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int v) const { glUniform1i(location(name), v); }
void ShaderProgram::set(const char* name, float v) const { glUniform1f(location(name), v); }
void ShaderProgram::set(const char* name, const glm::vec2& v) const { glUniform2fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec3& v) const { glUniform3fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::vec4& v) const { glUniform4fv(location(name), 1, glm::value_ptr(v)); }
void ShaderProgram::set(const char* name, const glm::mat4& v) const {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void ShaderProgram::set_array(const char* name, const float* values, int count) const {
  glUniform1fv(location(name), count, values);
}

}  // namespace lahaut::render
