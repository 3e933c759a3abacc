// SceneMeshes: the meshes `lahaut render`, `run` and `export` use, each from its command-line option
// (--house-mesh, --balloon-mesh, --bird-meshes) or else from the scene's [meshes] key, with where
// each came from; a mesh that fails to load is reported with the key that named it, so the user
// knows which scene line to fix and not only which file is bad.
#pragma once

#include <string>
#include <vector>

#include "physics/scene_spec.hpp"

namespace lahaut::cli {

struct SceneMeshes {
  struct Choice {
    std::string path;      // empty: the generated asset
    std::string named_by;  // "[meshes] house of scene SCENE" when the scene named it, else empty
  };
  Choice house, balloon, bird_up, bird_down;

  // bird_options: the --bird-meshes pair, or empty. scene: what --scene named (for the message).
  SceneMeshes(const std::string& house_option, const std::string& balloon_option,
              const std::vector<std::string>& bird_options, const SceneSpec& spec, const std::string& scene);

  // A loader's message about one of these files, with the scene key that named it added
  // ("...: OBJ-file is too small ([meshes] house of scene bad_mesh.toml)"); as it was otherwise.
  std::string explain(const std::string& message) const;
};

}  // namespace lahaut::cli
