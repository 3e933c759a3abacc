// The sandbox's GLFW input: keys to actions (key_bindings) and to the motor (arrows), mouse to
// the orbit camera. ImGui gets the mouse when the pointer is over a panel and the keyboard
// while a field is edited; a drag that began in the scene keeps going over a panel.
#pragma once

struct GLFWwindow;

namespace lahaut::sandbox {

struct SandboxState;
class OrbitController;

struct InputTargets {
  SandboxState* state = nullptr;
  OrbitController* orbit = nullptr;
  int viewport_height = 720;  // of the scene view, window pixels: scales orbit and pan
};

// Installs the callbacks (the window's user pointer becomes `targets`, which must outlive them).
// Call before creating the ImGuiLayer, whose backend chains to these.
void install_input(GLFWwindow* window, InputTargets* targets);

}  // namespace lahaut::sandbox
