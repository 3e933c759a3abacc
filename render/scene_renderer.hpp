// SceneRenderer: draws a WorldSnapshot with a Camera into the bound framebuffer: the sun's
// shadow pass (house + balloon instances), then ground, house, exhaust pipes, balloons (one
// instanced draw), curtains, strings (one GL_LINES batch), sky, and the blended window glass.
// It owns GL resources only; the snapshot is read each frame and never kept.
//
// Use (the sandbox's loop, or an offscreen render):
//   GlContext gl({.width = 1280, .height = 720, .visible = true, .samples = 4});
//   SceneRenderer renderer;                        // after the context: loads shaders, meshes
//   renderer.set_stage(stage_from_spec(spec));     // on every scene switch
//   Camera cam = *camera_preset("default", snapshot, aspect);   // or orbit_camera(...)
//   glBindFramebuffer(GL_FRAMEBUFFER, 0);          // window; or OffscreenTarget::bind()
//   renderer.draw(snapshot, cam, {0, 0, fb_width, fb_height});
//   renderer.stats().draw_calls ...                // FrameStats of that frame
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>

#include "anim/anim_snapshot.hpp"
#include "physics/scene_spec.hpp"
#include "physics/snapshot.hpp"
#include "render/camera.hpp"
#include "render/frame_stats.hpp"
#include "render/lighting.hpp"

namespace lahaut::render {

// What a scene has that the snapshot does not carry: where the ground is.
struct Stage {
  float ground_height = 0.0f;
  float ground_size = 80.0f;
};
Stage stage_from_spec(const SceneSpec& spec);

struct RendererOptions {
  // Empty: assets/meshes/house.obj, in house-frame units (a procedural house if the file is
  // missing). Set: a user mesh, which must load, scaled to the snapshot's house_size footprint.
  std::filesystem::path house_mesh;
  std::filesystem::path balloon_mesh;  // empty: assets/meshes/balloon.obj (user meshes scaled to radius 1)
  // Empty: assets/meshes/bird_up.obj and bird_down.obj. Set: the wings-up and wings-down morph
  // targets of a user's bird (same vertex count and order), scaled to the generated bird's span.
  std::filesystem::path bird_up_mesh, bird_down_mesh;
  int shadow_map_size = 2048;
  // Balloons whose radius covers more pixels than this get the detailed mesh, the others the
  // low one (llvmpipe: 0.9 s -> 0.4 s a frame for `up` at 1280x720; no visible difference);
  // those at or below balloon_impostor_pixels an impostor (render/balloon_lod.hpp; 0: none).
  float balloon_lod_pixels = 40.0f;
  float balloon_impostor_pixels = 12.0f;
  // The strings of balloons that far are drawn one in this many (render/string_lod.hpp; 1: all).
  int far_strings_keep_one_in = 4;
  bool shadows = true;
  // Balloons hidden behind other balloons (from the camera, and from the sun for the shadow
  // map) are not drawn (render/occlusion_culler.hpp; the picture is the same).
  bool occlusion_culling = true;
};

// The world's fixed parts that draw() draws (all by default). A hidden house casts no shadow
// either; a hidden sky leaves the fog colour the viewport is cleared to.
struct SceneParts {
  bool house = true;
  bool ground = true;
  bool sky = true;
};

// A viewport of the bound framebuffer, in pixels.
struct Viewport {
  int x = 0, y = 0, width = 1280, height = 720;
};

inline constexpr int kPipeRings = 32;
using PipeProfile = std::array<float, kPipeRings>;  // radius scale per ring, from the house outwards
static_assert(kPipeRings == kAnimPipeRings, "the anim layer's pipe profile feeds pipe.vert's rings");

class SceneRenderer {
 public:
  // Needs a current GL 3.3 context. Loads shaders, meshes and textures; a file that exists
  // but cannot be read throws RenderError; a missing generated asset gets a warning and a
  // procedural stand-in.
  explicit SceneRenderer(const RendererOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  void set_stage(const Stage& stage);
  Lighting& lighting() { return lighting_; }
  const Lighting& lighting() const { return lighting_; }
  // Exhaust pipes: 0 left (-x), 1 right (+x). Defaults to all ones.
  void set_pipe_profile(int pipe, const PipeProfile& radius_scale);
  void set_occlusion_culling(bool on);  // RendererOptions::occlusion_culling, from the next frame
  void set_parts(const SceneParts& parts);  // from the next frame

  // Draws into the framebuffer bound now (0 for a window, OffscreenTarget::fbo() offscreen),
  // clearing the viewport; leaves that framebuffer bound. Fills stats().
  // anim (optional, plain data): the birds (one instanced draw, and one in the shadow pass),
  // the exhaust pipes as it places and deforms them (replacing the fixed placeholder pipes and
  // set_pipe_profile; no pipes in it: none drawn), and the smoke and flame billboards (one
  // instanced draw, blended last). Without it: the placeholder pipes, no birds, no particles.
  void draw(const WorldSnapshot& snapshot, const Camera& camera, const Viewport& viewport,
            const AnimSnapshot* anim = nullptr);
  // A ghost over what is drawn in the viewport now (after draw()): another snapshot's balloons
  // and strings, blended at `alpha`, unshadowed, against their own depth (the viewport's depth
  // is cleared first, so the ghost shows through the scene under it). Adds to stats().
  void draw_ghost(const WorldSnapshot& snapshot, const Camera& camera, const Viewport& viewport, float alpha = 0.45f);
  const FrameStats& stats() const { return stats_; }

  const std::string& house_source() const;    // file or "procedural ..."
  const std::string& balloon_source() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Lighting lighting_;
  FrameStats stats_;
};

}  // namespace lahaut::render
