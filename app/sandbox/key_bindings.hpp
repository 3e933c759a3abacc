// The sandbox's actions and the keys bound to them, in one table that drives both the key
// callback and the Keys help panel. The arrows (thrust) are held keys, handled apart.
#pragma once

#include <optional>
#include <vector>

namespace lahaut::sandbox {

enum class Action {
  kAddBalloon,
  kReleaseBalloon,
  kAddTen,
  kReleaseTen,
  kTogglePause,
  kStepOnce,
  kReset,
  kSwitchBackend,
  kScreenshot,
  kToggleFollow,
  kFrameCamera,
  kTogglePanels,
};

struct KeyBinding {
  int key;     // GLFW_KEY_*
  bool shift;  // needs Shift; a key with no Shift binding of its own also fires with Shift
  Action action;
  const char* keys;  // as the help shows it
  const char* what;
};

const std::vector<KeyBinding>& key_bindings();
// The action of a key press (GLFW key and mods), if any.
std::optional<Action> action_for_key(int key, int mods);
// Rows for the help: the held keys that are not actions (arrows, mouse).
struct HelpRow {
  const char* keys;
  const char* what;
};
const std::vector<HelpRow>& extra_help_rows();

}  // namespace lahaut::sandbox
