#include "commands/scene_meshes.hpp"

namespace lahaut::cli {

namespace {

SceneMeshes::Choice pick(const std::string& option, const std::string& from_scene, const char* key,
                         const std::string& scene) {
  if (!option.empty()) return {option, ""};
  if (from_scene.empty()) return {"", ""};
  return {from_scene, std::string("[meshes] ") + key + " of scene " + scene};
}

}  // namespace

SceneMeshes::SceneMeshes(const std::string& house_option, const std::string& balloon_option,
                         const std::vector<std::string>& bird_options, const SceneSpec& spec,
                         const std::string& scene)
    : house(pick(house_option, spec.meshes.house, "house", scene)),
      balloon(pick(balloon_option, spec.meshes.balloon, "balloon", scene)) {
  const bool birds = bird_options.size() == 2;
  bird_up = pick(birds ? bird_options[0] : "", spec.meshes.bird_up, "bird_up", scene);
  bird_down = pick(birds ? bird_options[1] : "", spec.meshes.bird_down, "bird_down", scene);
}

std::string SceneMeshes::explain(const std::string& message) const {
  // The loaders name the file in every message (docs/robustness.md's mesh rows): the first
  // scene-named file the message holds is the one that failed.
  for (const Choice* c : {&house, &balloon, &bird_up, &bird_down})
    if (!c->named_by.empty() && message.find(c->path) != std::string::npos) {
      std::string m = message;
      while (!m.empty() && m.back() == '.') m.pop_back();  // assimp's sentences end with a full stop
      return m + " (" + c->named_by + ")";
    }
  return message;
}

}  // namespace lahaut::cli
