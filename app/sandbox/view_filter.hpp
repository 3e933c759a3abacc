// ViewToggles: which parts of the scene the sandbox draws. Balloons, strings and curtains are
// hidden by clearing them in a copy of the snapshot handed to the renderer; shadows by
// rebuilding the renderer without them (RendererOptions::shadows); the house, the ground and
// the sky through SceneRenderer::set_parts.
#pragma once

#include "anim/anim_snapshot.hpp"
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
  // Balloons and strings hidden behind other balloons left out of the drawing (the picture is
  // the same; RendererOptions::occlusion_culling): off to see what it saves.
  bool cull_hidden = true;
  // The animation layer: hidden by leaving them out of a copy of the AnimSnapshot.
  bool birds = true;
  bool pipes = true;
  bool smoke = true;
  bool flames = true;
};

// What the renderer is given: `in` with the hidden parts left out (out is reused).
void filter_snapshot(const WorldSnapshot& in, const ViewToggles& view, WorldSnapshot& out);
// The same for the animation layer: birds, pipes, smoke (glow 0) and flames (glow > 0).
void filter_anim(const AnimSnapshot& in, const ViewToggles& view, AnimSnapshot& out);

}  // namespace lahaut::sandbox
