// ViewToggles: which parts of the scene the sandbox draws. Balloons, strings and curtains are
// hidden by clearing them in a copy of the snapshot handed to the renderer; shadows by
// rebuilding the renderer without them (RendererOptions::shadows). The house, the ground and
// the sky have no hook in SceneRenderer yet, so their toggles are shown disabled.
#pragma once

#include "physics/snapshot.hpp"

namespace lahaut::sandbox {

struct ViewToggles {
  bool house = true;
  bool balloons = true;
  bool strings = true;
  bool curtains = true;
  bool ground = true;
  bool sky = true;
  bool shadows = true;
};

// What the renderer is given: `in` with the hidden parts left out (out is reused).
void filter_snapshot(const WorldSnapshot& in, const ViewToggles& view, WorldSnapshot& out);

}  // namespace lahaut::sandbox
