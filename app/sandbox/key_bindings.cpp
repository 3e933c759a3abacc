#include "sandbox/key_bindings.hpp"

#include <GLFW/glfw3.h>

namespace lahaut::sandbox {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> table{
      {GLFW_KEY_A, false, Action::kAddBalloon, "A", "add a balloon at the chimney"},
      {GLFW_KEY_R, false, Action::kReleaseBalloon, "R", "release a balloon"},
      {GLFW_KEY_A, true, Action::kAddTen, "Shift+A", "add 10 balloons"},
      {GLFW_KEY_R, true, Action::kReleaseTen, "Shift+R", "release 10 balloons"},
      {GLFW_KEY_SPACE, false, Action::kTogglePause, "Space", "pause / run"},
      {GLFW_KEY_N, false, Action::kStepOnce, "N", "one step (when paused)"},
      {GLFW_KEY_BACKSPACE, false, Action::kReset, "Backspace", "reset the scene"},
      {GLFW_KEY_TAB, false, Action::kSwitchBackend, "Tab",
       "switch backend (custom / bullet), same scene"},
      {GLFW_KEY_F12, false, Action::kScreenshot, "F12", "screenshot to lahaut_YYYYmmdd_HHMMSS.png"},
      {GLFW_KEY_F, false, Action::kToggleFollow, "F", "camera follows the house (on / off)"},
      {GLFW_KEY_C, false, Action::kFrameCamera, "C", "frame the house and canopy"},
      {GLFW_KEY_F1, false, Action::kTogglePanels, "F1", "show / hide the panels"},
  };
  return table;
}

std::optional<Action> action_for_key(int key, int mods) {
  if ((mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) != 0)
    return std::nullopt;  // not ours
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  // An exact Shift match first (Shift+A is not A); then a binding that ignores Shift.
  for (const KeyBinding& b : key_bindings())
    if (b.key == key && b.shift == shift) return b.action;
  for (const KeyBinding& b : key_bindings())
    if (b.key == key && !b.shift) return b.action;
  return std::nullopt;
}

const std::vector<HelpRow>& extra_help_rows() {
  static const std::vector<HelpRow> rows{
      {"Left / Right", "motor: -x / +x, thrust.per_event per key event"},
      {"Up / Down", "motor: -z / +z (away from / towards the default view)"},
      {"left drag", "orbit the camera"},
      {"right drag", "pan (shifts the followed target)"},
      {"wheel", "zoom"},
  };
  return rows;
}

}  // namespace lahaut::sandbox
