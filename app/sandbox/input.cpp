#include "sandbox/input.hpp"

#include <GLFW/glfw3.h>

#include <optional>

#include "sandbox/imgui_layer.hpp"
#include "sandbox/orbit_controller.hpp"
#include "sandbox/sandbox_state.hpp"

namespace lahaut::sandbox {

namespace {

InputTargets& targets(GLFWwindow* w) {
  return *static_cast<InputTargets*>(glfwGetWindowUserPointer(w));
}

std::optional<Arrow> arrow_of(int key) {
  switch (key) {
    case GLFW_KEY_LEFT:
      return Arrow::kLeft;
    case GLFW_KEY_RIGHT:
      return Arrow::kRight;
    case GLFW_KEY_UP:
      return Arrow::kUp;
    case GLFW_KEY_DOWN:
      return Arrow::kDown;
    default:
      return std::nullopt;
  }
}

void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  SandboxState& s = *targets(w).state;
  const std::optional<Arrow> arrow = arrow_of(key);
  if (action == GLFW_RELEASE) {
    if (arrow) s.thrust.release(*arrow);  // always, or a motor could stay on behind a text field
    return;
  }
  if (ImGuiLayer::wants_keyboard()) return;
  if (arrow) {
    s.thrust.press(*arrow, s.tunables.scene.thrust);  // press and auto-repeat: one event each
    return;
  }
  if (action != GLFW_PRESS) return;
  if (const auto a = action_for_key(key, mods)) s.request(*a);
}

void on_mouse_button(GLFWwindow* w, int button, int action, int /*mods*/) {
  OrbitController& orbit = *targets(w).orbit;
  const auto kind = button == GLFW_MOUSE_BUTTON_LEFT ? OrbitController::Drag::kOrbit
                    : (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE)
                        ? OrbitController::Drag::kPan
                        : OrbitController::Drag::kNone;
  if (kind == OrbitController::Drag::kNone) return;
  if (action == GLFW_PRESS) {
    if (ImGuiLayer::wants_mouse() || orbit.dragging() != OrbitController::Drag::kNone) return;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    orbit.begin_drag(kind, x, y);
  } else if (action == GLFW_RELEASE && orbit.dragging() == kind) {
    orbit.end_drag();
  }
}

void on_cursor(GLFWwindow* w, double x, double y) {
  InputTargets& t = targets(w);
  t.orbit->move_to(x, y, t.viewport_height);
}

void on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
  if (ImGuiLayer::wants_mouse()) return;
  targets(w).orbit->zoom(dy);
}

void on_focus(GLFWwindow* w, int focused) {
  if (focused) return;
  // Keys released while another window has the focus never reach us: let go of everything.
  InputTargets& t = targets(w);
  t.state->thrust.clear();
  t.orbit->end_drag();
}

}  // namespace

void install_input(GLFWwindow* window, InputTargets* t) {
  glfwSetWindowUserPointer(window, t);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetWindowFocusCallback(window, on_focus);
}

}  // namespace lahaut::sandbox
