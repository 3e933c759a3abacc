#include "render/gl_context.hpp"

#include <epoxy/gl.h>
// epoxy must come first: GLFW then skips its own GL header.
#include <GLFW/glfw3.h>

#include "render/render_error.hpp"

namespace lahaut::render {

namespace {

int g_live_contexts = 0;

// GLFW reports errors through a callback; the context constructor turns a failure into one
// RenderError line, so the callback stays silent.
void quiet_error_callback(int, const char*) {}

}  // namespace

GlContext::GlContext(const ContextOptions& o) {
  glfwSetErrorCallback(quiet_error_callback);
  if (g_live_contexts == 0 && glfwInit() != GLFW_TRUE) throw RenderError(kNoContextMessage);
  ++g_live_contexts;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, o.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, o.samples);
  window_ = glfwCreateWindow(o.width > 0 ? o.width : 64, o.height > 0 ? o.height : 64, o.title.c_str(), nullptr,
                             nullptr);
  if (window_ == nullptr) {
    if (--g_live_contexts == 0) glfwTerminate();
    throw RenderError(kNoContextMessage);
  }
  glfwMakeContextCurrent(window_);
  if (epoxy_gl_version() < 33) {
    glfwDestroyWindow(window_);
    if (--g_live_contexts == 0) glfwTerminate();
    throw RenderError(kNoContextMessage);
  }
  if (o.visible) glfwSwapInterval(o.vsync ? 1 : 0);
}

GlContext::~GlContext() {
  glfwDestroyWindow(window_);
  if (--g_live_contexts == 0) glfwTerminate();
}

void GlContext::make_current() const { glfwMakeContextCurrent(window_); }

std::string GlContext::renderer_name() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s != nullptr ? s : "";
}

std::string GlContext::version() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s != nullptr ? s : "";
}

}  // namespace lahaut::render
