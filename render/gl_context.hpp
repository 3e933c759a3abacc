// GlContext: a GLFW window with an OpenGL 3.3 core context, made current. Hidden for offscreen
// rendering (then draw into an OffscreenTarget), visible for the sandbox.
#pragma once

#include <string>

struct GLFWwindow;

namespace lahaut::render {

struct ContextOptions {
  int width = 64;
  int height = 64;
  bool visible = false;
  std::string title = "Lahaut";
  int samples = 0;    // multisampling of the window's own framebuffer (the sandbox may want 4)
  bool vsync = true;  // only meaningful for a visible window
};

class GlContext {
 public:
  // Throws RenderError(kNoContextMessage) when no display or no 3.3 core context is possible.
  explicit GlContext(const ContextOptions& options = {});
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  GLFWwindow* window() const { return window_; }
  void make_current() const;
  std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version() const;        // GL_VERSION

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace lahaut::render
