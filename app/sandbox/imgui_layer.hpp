// ImGuiLayer: Dear ImGui on the sandbox window (GLFW platform backend, OpenGL 3 renderer
// backend), with the sandbox's font and style. Create it after the sandbox's own GLFW callbacks
// are installed: the backend chains to them.
#pragma once

struct GLFWwindow;

namespace lahaut::sandbox {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void begin_frame();
  void end_frame();  // draws the frame's panels into the bound framebuffer

  // Whether ImGui wants this input (the pointer is over a panel, a field is being edited).
  static bool wants_mouse();
  static bool wants_keyboard();
};

}  // namespace lahaut::sandbox
