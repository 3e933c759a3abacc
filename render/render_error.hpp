// RenderError: what the renderer throws for anything a user can fix (no GL context, a mesh or
// texture that exists but cannot be read, a bad output size). One line, names the file.
#pragma once

#include <stdexcept>
#include <string>

namespace lahaut::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kNoContextMessage =
    "cannot create an OpenGL 3.3 context (no display? run under xvfb-run -a)";

}  // namespace lahaut::render
