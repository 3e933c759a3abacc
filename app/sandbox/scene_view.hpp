// SceneView: draws the running scene into the sandbox's viewport: the one simulation, or with
// the comparison on (compare_view.hpp) both backends: split (custom left, bullet right, a label
// on each half) or ghost (the twin's balloons and strings translucent over the scene, a label
// saying so). Hidden parts (the View panel) are left out of both. Needs an ImGui frame begun
// (the labels go on its foreground) and the window's framebuffer bound.
#pragma once

#include "render/camera.hpp"
#include "render/scene_renderer.hpp"
#include "sandbox/sandbox_state.hpp"

namespace lahaut::sandbox {

// The aspect the camera is framed for: half the viewport's width in the split view.
float view_aspect(const render::Viewport& viewport, CompareMode mode);

class SceneView {
 public:
  // primary: what is drawn of the sandbox's simulation (its last sane state). ui_scale:
  // framebuffer pixels per window pixel; fb_height: the framebuffer's height. target: where the
  // scene goes in the bound framebuffer when not `viewport` itself (a scaled view's smaller
  // one; the labels stay on `viewport`). Returns the renderer's CPU milliseconds for all of it.
  double draw(render::SceneRenderer& renderer, const SandboxState& state, const WorldSnapshot& primary,
              const render::Camera& camera, const render::Viewport& viewport, float ui_scale, int fb_height,
              const render::Viewport* target = nullptr);

 private:
  WorldSnapshot drawn_[2];      // the snapshots as drawn (hidden parts left out), reused
  AnimSnapshot drawn_anim_[2];  // the animation layers as drawn
};

}  // namespace lahaut::sandbox
