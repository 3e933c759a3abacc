#include "sandbox/imgui_layer.hpp"

#include <epoxy/gl.h>
// epoxy first: GLFW then skips its own GL header.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <filesystem>

namespace lahaut::sandbox {

namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontSize = 15.0f;

void apply_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 4.0f;
  s.FrameRounding = 3.0f;
  s.GrabRounding = 3.0f;
  s.WindowBorderSize = 0.0f;
  s.FramePadding = {6.0f, 3.0f};
  s.ItemSpacing = {6.0f, 4.0f};
  s.WindowPadding = {8.0f, 8.0f};
  s.ScrollbarSize = 10.0f;
  s.Colors[ImGuiCol_WindowBg].w = 0.88f;
  s.Colors[ImGuiCol_Header] = {0.20f, 0.33f, 0.52f, 0.80f};
  s.Colors[ImGuiCol_HeaderHovered] = {0.26f, 0.42f, 0.66f, 0.90f};
}

}  // namespace

ImGuiLayer::ImGuiLayer(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's directory: the layout is fixed anyway
  if (std::filesystem::exists(kFont)) io.Fonts->AddFontFromFileTTF(kFont, kFontSize);
  apply_style();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::end_frame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::wants_mouse() {
  return ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse;
}
bool ImGuiLayer::wants_keyboard() {
  return ImGui::GetCurrentContext() != nullptr &&
         (ImGui::GetIO().WantCaptureKeyboard || ImGui::GetIO().WantTextInput);
}

}  // namespace lahaut::sandbox
