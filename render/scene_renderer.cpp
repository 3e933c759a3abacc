#include "render/scene_renderer.hpp"

#include <epoxy/gl.h>

#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

#include "asset_io/asset_paths.hpp"
#include "asset_io/mesh_fit.hpp"
#include "render/balloon_batch.hpp"
#include "render/billboard_batch.hpp"
#include "render/bird_batch.hpp"
#include "render/curtain_mesh.hpp"
#include "render/gpu_mesh.hpp"
#include "asset_io/procedural.hpp"
#include "render/render_error.hpp"
#include "render/shader_program.hpp"
#include "render/shadow_map.hpp"
#include "render/sky_box.hpp"
#include "render/string_batch.hpp"
#include "render/string_lod.hpp"

namespace lahaut::render {

namespace fs = std::filesystem;

Stage stage_from_spec(const SceneSpec& spec) {
  return {static_cast<float>(spec.ground.height), static_cast<float>(spec.ground.size)};
}

namespace {

constexpr int kTextureUnit = 0, kShadowUnit = 1, kSkyUnit = 2;

// Exhaust pipes, house frame: at the back wall, pointing -z.
constexpr float kPipeRadius = 0.06f, kPipeLength = 0.35f;
const glm::vec3 kPipeBase[2] = {{-0.9f, 0.4f, -1.5f}, {0.9f, 0.4f, -1.5f}};

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A generated asset: a procedural stand-in (and a warning) only when the file is missing.
assets::MeshData generated_mesh(const char* relative, const char* what, assets::MeshData (*fallback)()) {
  const fs::path path = assets::asset_path(relative);
  if (!fs::exists(path)) {
    assets::MeshData m = fallback();
    assets::warn(std::string(what) + " mesh " + path.string() + " not found: drawing a " + m.source);
    return m;
  }
  return assets::load_mesh(path);
}

Texture generated_texture(const char* relative, const char* what, assets::Image (*fallback)()) {
  const fs::path path = assets::asset_path(relative);
  if (!fs::exists(path)) {
    assets::warn(std::string(what) + " texture " + path.string() + " not found: using a procedural one");
    return make_texture(fallback());
  }
  return make_texture(assets::load_image(path));
}

assets::Image procedural_grass() {
  return assets::make_image(128, 128, [](float u, float v) {
    // Cheap value noise from a few sines: a mottled lawn, seamless on the unit square.
    const float k = 6.2831853f;
    const float n = 0.5f + 0.18f * std::sin(k * (3 * u + 2 * v)) + 0.14f * std::sin(k * (7 * u - 5 * v)) +
                    0.10f * std::sin(k * (13 * u + 11 * v)) + 0.08f * std::sin(k * (29 * u - 23 * v));
    return glm::vec3(0.30f + 0.10f * n, 0.52f + 0.16f * n, 0.18f + 0.06f * n);
  });
}

assets::MeshData default_balloon() { return assets::make_balloon(); }
assets::MeshData low_balloon() { return assets::make_balloon(12, 8); }
assets::MeshData default_house() { return assets::make_box_house(); }
assets::MeshData default_pipe() { return assets::make_pipe(); }

// An animation-layer pipe: the unit cylinder (+y, radius 1, length 1) turned onto its axis,
// scaled to its rest radius and length, at its base (world).
glm::mat4 pipe_matrix(const AnimPipe& p) {
  const glm::vec3 base = finite(p.base) ? p.base : glm::vec3(0.0f);
  glm::vec3 y = finite(p.axis) && glm::length(p.axis) > 1e-6f ? glm::normalize(p.axis) : glm::vec3(0, 0, -1);
  const glm::vec3 helper = std::abs(y.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 x = glm::normalize(glm::cross(helper, y)), z = glm::cross(x, y);
  const float r = std::isfinite(p.radius) ? std::clamp(p.radius, 0.0f, 100.0f) : 0.0f;
  const float len = std::isfinite(p.length) ? std::clamp(p.length, 0.0f, 100.0f) : 0.0f;
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(x * r, 0.0f);
  m[1] = glm::vec4(y * len, 0.0f);
  m[2] = glm::vec4(z * r, 0.0f);
  m[3] = glm::vec4(base, 1.0f);
  return m;
}

std::array<float, kPipeRings> clamped_profile(const AnimPipe& p) {
  std::array<float, kPipeRings> out;
  for (int i = 0; i < kPipeRings; ++i)
    out[i] = std::isfinite(p.profile[i]) ? std::clamp(p.profile[i], 0.0f, 20.0f) : 1.0f;
  return out;
}

}  // namespace

// What every pass of one frame shares.
struct FrameState {
  glm::mat4 view, projection, view_proj, house_model;
  glm::vec3 eye, towards_sun, fog;
};

struct SceneRenderer::Impl {
  RendererOptions options;
  SceneParts parts;
  Stage stage;
  ShaderProgram lit, pipe, balloon, shadow, shadow_instanced, line;
  ShaderProgram impostor, impostor_shadow;  // far balloons (balloon_batch, balloon_lod)
  ShaderProgram bird, bird_shadow, billboard;  // the animation layer (bird_batch, billboard_batch)
  std::optional<BirdBatch> birds;
  std::optional<BillboardBatch> billboards;
  const AnimSnapshot* anim = nullptr;  // this frame's, or null
  std::optional<GpuMesh> house, pipe_mesh, ground;
  bool user_house = false;
  std::optional<BalloonBatch> balloons;
  StringBatch strings;
  WorldSnapshot drawn_strings;  // the snapshot's strings less the thinned far ones, reused
  CurtainMesh curtains;
  std::optional<SkyBox> sky;
  std::optional<ShadowMap> shadow_map;
  Texture ground_texture;
  PipeProfile profiles[2];
  std::string house_source, balloon_source;
  glm::vec2 ground_built{-1.0f};  // (height, size) the ground mesh was built for

  glm::mat4 house_model(const WorldSnapshot& s) const {
    const glm::vec3 p = finite(s.house_position) ? s.house_position : glm::vec3(0.0f);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), p);
    if (!user_house) return m;
    // A user's mesh: its footprint scaled (uniformly) to the house's box, base on the ground.
    const glm::vec3 lo = house->bounds_min(), hi = house->bounds_max(), ext = glm::max(hi - lo, glm::vec3(1e-6f));
    const glm::vec3 size = finite(s.house_size) ? s.house_size : glm::vec3(4.4f, 2.4f, 3.0f);
    const float k = std::min(size.x / ext.x, size.z / ext.z);
    m = glm::scale(m, glm::vec3(k));
    return glm::translate(m, glm::vec3(-(lo.x + hi.x) * 0.5f, -lo.y, -(lo.z + hi.z) * 0.5f));
  }

  void ensure_ground() {
    const glm::vec2 want{stage.ground_height, stage.ground_size};
    if (ground && want == ground_built) return;
    // The lawn runs on past the physics' slab towards the horizon (fog hides its edge).
    ground.emplace(assets::make_ground(std::max(stage.ground_size, 1200.0f), stage.ground_height, 7.0f));
    ground_built = want;
  }

  // The house and every balloon instance, from the sun, into the depth map.
  void shadow_pass(FrameStats& st, const FrameState& f) {
    shadow_map->begin();
    glDisable(GL_CULL_FACE);
    if (parts.house) {
      shadow.use();
      shadow.set("u_light_matrix", shadow_map->light_matrix());
      shadow.set("u_model", f.house_model);
      house->bind();
      for (size_t i = 0; i < house->parts().size(); ++i)
        if (!house->parts()[i].material.glass) house->draw_part(st, i);
    }
    shadow_instanced.use();
    shadow_instanced.set("u_light_matrix", shadow_map->light_matrix());
    balloons->draw_shadow_meshes(st);
    impostor_shadow.use();
    impostor_shadow.set("u_light_matrix", shadow_map->light_matrix());
    impostor_shadow.set("u_towards_sun", f.towards_sun);
    balloons->draw_shadow_impostors(st);
    if (birds->count() > 0) {
      bird_shadow.use();
      bird_shadow.set("u_light_matrix", shadow_map->light_matrix());
      birds->draw_shadow(st);
    }
    shadow_map->end();
    st.shadow_draw_calls = st.draw_calls;
  }

  void use_with_frame(const ShaderProgram& p, const FrameState& f, const Lighting& L) const {
    p.use();
    p.set("u_view_proj", f.view_proj);
    p.set("u_camera_pos", f.eye);
    p.set("u_towards_sun", f.towards_sun);
    p.set("u_sun_color", L.sun_color);
    p.set("u_sky_ambient", L.sky_ambient);
    p.set("u_ground_ambient", L.ground_ambient);
    p.set("u_light_matrix", shadow_map->light_matrix());
    p.set("u_shadow_map", kShadowUnit);
    p.set("u_shadows_on", options.shadows ? 1 : 0);
    p.set("u_shadow_texel", 1.0f / static_cast<float>(shadow_map->size()));
    p.set("u_shadow_world_texel", shadow_map->world_texel());
    p.set("u_shadow_softness", std::max(1.5f, L.shadow_softness / shadow_map->world_texel()));
    p.set("u_fog_color", f.fog);
    p.set("u_fog_density", L.fog_density);
    p.set("u_exposure", L.exposure);
  }

  // mode: 0 opaque, 1 glass, 2 curtain cloth, 3 ground (see lit.frag).
  static void set_material(const ShaderProgram& p, const assets::Material& m, const Texture* tex, int mode) {
    p.set("u_color", m.color);
    p.set("u_specular", m.specular);
    p.set("u_shininess", std::max(1.0f, m.shininess));
    p.set("u_opacity", m.opacity);
    p.set("u_mode", mode);
    p.set("u_texture", kTextureUnit);
    p.set("u_sky", kSkyUnit);
    p.set("u_use_texture", tex != nullptr ? 1 : 0);
    // Where a material has a texture, the texture carries the colour (the generated .mtl's rule).
    if (tex != nullptr) {
      p.set("u_color", glm::vec3(1.0f));
      tex->bind(kTextureUnit);
    }
  }

  void draw_ground(FrameStats& st, const FrameState& f, const Lighting& L) {
    if (!parts.ground) return;
    use_with_frame(lit, f, L);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    lit.set("u_model", glm::mat4(1.0f));
    lit.set("u_two_sided", 0);
    set_material(lit, ground->parts()[0].material, &ground_texture, 3);
    ground->bind();
    ground->draw_all(st);
  }

  // The opaque parts, or the glass ones (blended over the curtains behind them). Two-sided:
  // generated and user meshes may be open.
  void draw_house(FrameStats& st, const FrameState& f, const Lighting& L, bool glass) {
    if (!parts.house) return;
    glDisable(GL_CULL_FACE);
    use_with_frame(lit, f, L);
    lit.set("u_model", f.house_model);
    lit.set("u_two_sided", glass ? 1 : 0);
    house->bind();
    for (size_t i = 0; i < house->parts().size(); ++i) {
      const assets::MeshPart& part = house->parts()[i];
      if (part.material.glass != glass) continue;
      set_material(lit, part.material, house->texture(i), glass ? 1 : 0);
      house->draw_part(st, i);
    }
  }

  // Unit cylinders turned from +y to -z at the back wall, scaled per ring by their profiles.
  void draw_pipes(FrameStats& st, const FrameState& f, const Lighting& L) {
    glDisable(GL_CULL_FACE);
    use_with_frame(pipe, f, L);
    pipe.set("u_two_sided", 1);
    set_material(pipe, pipe_mesh->parts()[0].material, pipe_mesh->texture(0), 0);
    pipe_mesh->bind();
    if (anim != nullptr) {  // the animation layer's pipes: placed, sized and deformed by it
      for (const AnimPipe& p : anim->pipes) {
        pipe.set("u_model", pipe_matrix(p));
        pipe.set_array("u_radius_profile[0]", clamped_profile(p).data(), kPipeRings);
        pipe_mesh->draw_all(st);
      }
      return;
    }
    for (int k = 0; k < 2; ++k) {
      glm::mat4 m = glm::translate(f.house_model, kPipeBase[k]);
      m = glm::rotate(m, glm::radians(-90.0f), glm::vec3(1, 0, 0));
      m = glm::scale(m, glm::vec3(kPipeRadius, kPipeLength, kPipeRadius));
      pipe.set("u_model", m);
      pipe.set_array("u_radius_profile[0]", profiles[k].data(), kPipeRings);
      pipe_mesh->draw_all(st);
    }
  }

  // The birds (opaque, one instanced draw) and the smoke and flames (blended, one instanced draw).
  void draw_birds(FrameStats& st, const FrameState& f, const Lighting& L) {
    if (birds->count() == 0) return;
    glDisable(GL_CULL_FACE);
    use_with_frame(bird, f, L);
    bird.set("u_color", birds->material().color);
    birds->draw(st);
  }
  void draw_billboards(FrameStats& st, const FrameState& f, const Lighting& L) {
    if (billboards->count() == 0) return;
    glDisable(GL_CULL_FACE);
    use_with_frame(billboard, f, L);
    billboard.set("u_camera_right", glm::vec3(f.view[0][0], f.view[1][0], f.view[2][0]));
    billboard.set("u_camera_up", glm::vec3(f.view[0][1], f.view[1][1], f.view[2][1]));
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
    billboards->draw(st);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }

  // The mesh levels, then the impostors (their quads face the camera: no culling). alpha < 1:
  // a ghost over a scene already drawn, without shadows (the map holds the other scene's).
  void draw_balloons(FrameStats& st, const FrameState& f, const Lighting& L, float alpha = 1.0f) {
    glEnable(GL_CULL_FACE);
    use_with_frame(balloon, f, L);
    balloon.set("u_alpha", alpha);
    balloon.set("u_latex", L.latex_transmission);
    if (alpha < 1.0f) balloon.set("u_shadows_on", 0);
    balloons->draw_meshes(st);
    glDisable(GL_CULL_FACE);
    use_with_frame(impostor, f, L);
    impostor.set("u_alpha", alpha);
    impostor.set("u_latex", L.latex_transmission);
    if (alpha < 1.0f) impostor.set("u_shadows_on", 0);
    impostor.set("u_camera_up", glm::vec3(f.view[0][1], f.view[1][1], f.view[2][1]));
    balloons->draw_impostors(st);
  }

  void draw_curtains(FrameStats& st, const FrameState& f, const Lighting& L) {
    glDisable(GL_CULL_FACE);
    use_with_frame(lit, f, L);
    lit.set("u_model", glm::mat4(1.0f));
    lit.set("u_two_sided", 1);
    assets::Material cloth;
    cloth.color = {0.85f, 0.42f, 0.38f};
    cloth.specular = 0.02f;
    set_material(lit, cloth, nullptr, 2);
    curtains.draw(st);
  }

  // Thin and pale, a little transparent; drawn over the sky so they blend with it.
  void draw_strings(FrameStats& st, const FrameState& f, const Lighting& L, float alpha = 1.0f) {
    use_with_frame(line, f, L);
    line.set("u_color", glm::vec3(0.70f, 0.68f, 0.62f));
    line.set("u_alpha", 0.45f * alpha);
    strings.draw(st);
  }

  // The balloons (all three levels) and the strings (far ones thinned) of a snapshot, uploaded.
  // Culling (render/occlusion_culler.hpp) needs the spheres inside and around the built-in
  // balloon: none with a user's mesh. The camera's buffer has the viewport's pixels up to 720
  // rows, half as many above (film at 1280x720: 62% of the balloons culled).
  BalloonCulling culling(const Camera& camera, const Viewport& vp, const FrameState& f, bool for_shadows) const {
    BalloonCulling c;
    if (!options.occlusion_culling || !options.balloon_mesh.empty()) return c;
    c.camera_on = true;
    const int shrink = vp.height > 720 ? 2 : 1;
    c.camera = perspective_occlusion_view(camera.eye, camera.target - camera.eye, camera.up, camera.fov_y_deg,
                                          camera.near_plane, vp.width / shrink, vp.height / shrink);
    c.sun_on = for_shadows && options.shadows;
    c.towards_sun = f.towards_sun;
    return c;
  }

  void upload_canopy(const WorldSnapshot& s, FrameStats& st, const Camera& camera, const Viewport& vp,
                     const BalloonCulling& culling) {
    const float ppu = pixels_per_unit(vp.height, camera.fov_y_deg);
    balloons->upload(s, st, camera.eye, ppu, {options.balloon_lod_pixels, options.balloon_impostor_pixels}, culling);
    st.strings_thinned = thin_far_strings(
        s, camera.eye, ppu, {options.balloon_impostor_pixels, options.far_strings_keep_one_in}, drawn_strings);
    strings.upload(drawn_strings, st, balloons->camera_occlusion());
  }

  FrameState frame_state(const WorldSnapshot& s, const Camera& camera, const Viewport& vp, const Lighting& L) const {
    const float aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(1, vp.height));
    FrameState f;
    f.view = camera.view();
    f.projection = camera.projection(aspect);
    f.view_proj = f.projection * f.view;
    f.house_model = house_model(s);
    f.eye = camera.eye;
    f.towards_sun = glm::normalize(L.towards_sun);
    f.fog = sky->horizon_color();
    return f;
  }
};

SceneRenderer::SceneRenderer(const RendererOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.options = options;
  r.lit = ShaderProgram::from_assets("lit", "lit");
  r.pipe = ShaderProgram::from_assets("pipe", "lit");
  r.balloon = ShaderProgram::from_assets("balloon", "balloon");
  r.shadow = ShaderProgram::from_assets("shadow", "shadow");
  r.shadow_instanced = ShaderProgram::from_assets("shadow_instanced", "shadow");
  r.impostor = ShaderProgram::from_assets("impostor", "impostor");
  r.impostor_shadow = ShaderProgram::from_assets("impostor_shadow", "shadow");
  r.line = ShaderProgram::from_assets("line", "line");
  r.bird = ShaderProgram::from_assets("bird", "bird");
  r.bird_shadow = ShaderProgram::from_assets("bird_shadow", "shadow");
  r.billboard = ShaderProgram::from_assets("billboard", "billboard");
  r.birds.emplace(load_bird_meshes(options.bird_up_mesh, options.bird_down_mesh));
  r.billboards.emplace();

  assets::MeshData house = options.house_mesh.empty() ? generated_mesh("meshes/house.obj", "house", default_house)
                                              : assets::load_mesh(options.house_mesh);
  r.user_house = !options.house_mesh.empty();
  r.house_source = house.source;
  r.house.emplace(house);

  assets::MeshData balloon, balloon_low;
  if (options.balloon_mesh.empty()) {
    balloon = generated_mesh("meshes/balloon.obj", "balloon", default_balloon);
    balloon_low = generated_mesh("meshes/balloon_low.obj", "low balloon", low_balloon);
  } else {
    // A user's balloon, whatever its size: fitted to the two spheres (big one radius 1 at the
    // origin, the knot below), as the generated one is made.
    balloon = assets::load_mesh(options.balloon_mesh);
    assets::fit_balloon(balloon);
    balloon_low = balloon;
  }
  r.balloon_source = balloon.source;
  r.balloons.emplace(balloon, balloon_low);
  r.pipe_mesh.emplace(generated_mesh("meshes/pipe.obj", "pipe", default_pipe));
  r.ground_texture = generated_texture("textures/ground.png", "ground", procedural_grass);
  r.sky.emplace();
  r.shadow_map.emplace(options.shadow_map_size);
  for (PipeProfile& p : r.profiles) p.fill(1.0f);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::set_stage(const Stage& stage) { impl_->stage = stage; }

void SceneRenderer::set_occlusion_culling(bool on) { impl_->options.occlusion_culling = on; }
void SceneRenderer::set_parts(const SceneParts& parts) { impl_->parts = parts; }

void SceneRenderer::set_pipe_profile(int pipe, const PipeProfile& radius_scale) {
  if (pipe < 0 || pipe > 1) return;
  for (int i = 0; i < kPipeRings; ++i)
    impl_->profiles[pipe][i] = std::isfinite(radius_scale[i]) ? std::clamp(radius_scale[i], 0.0f, 20.0f) : 1.0f;
}

const std::string& SceneRenderer::house_source() const { return impl_->house_source; }
const std::string& SceneRenderer::balloon_source() const { return impl_->balloon_source; }

void SceneRenderer::draw(const WorldSnapshot& snapshot, const Camera& camera, const Viewport& vp,
                         const AnimSnapshot* anim) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& r = *impl_;
  r.anim = anim;
  stats_ = FrameStats{};
  GLint target_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);

  const FrameState f = r.frame_state(snapshot, camera, vp, lighting_);
  r.ensure_ground();
  r.upload_canopy(snapshot, stats_, camera, vp, r.culling(camera, vp, f, true));
  r.curtains.upload(snapshot, stats_);
  r.birds->upload(anim, stats_);
  r.billboards->upload(anim, camera.eye, stats_);

  Bounds casters = house_bounds(snapshot);
  casters.add(canopy_bounds(snapshot));
  r.shadow_map->fit(casters, f.towards_sun, r.stage.ground_height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  if (r.options.shadows) r.shadow_pass(stats_, f);

  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  glClearColor(std::pow(f.fog.r, 1 / 2.2f), std::pow(f.fog.g, 1 / 2.2f), std::pow(f.fog.b, 1 / 2.2f), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  r.shadow_map->bind_texture(kShadowUnit);
  r.sky->bind_cubemap(kSkyUnit);

  r.draw_ground(stats_, f, lighting_);
  r.draw_house(stats_, f, lighting_, false);
  r.draw_pipes(stats_, f, lighting_);
  r.draw_balloons(stats_, f, lighting_);
  r.draw_birds(stats_, f, lighting_);
  r.draw_curtains(stats_, f, lighting_);

  // The sky where nothing was drawn, then what blends over things: strings, window glass.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  if (r.parts.sky) r.sky->draw(stats_, f.view, f.projection, f.towards_sun);
  glDepthFunc(GL_LESS);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  r.draw_strings(stats_, f, lighting_);
  r.draw_house(stats_, f, lighting_, true);
  r.draw_billboards(stats_, f, lighting_);

  glDisable(GL_BLEND);
  r.anim = nullptr;
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  glUseProgram(0);
  glActiveTexture(GL_TEXTURE0);
  stats_.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void SceneRenderer::draw_ghost(const WorldSnapshot& snapshot, const Camera& camera, const Viewport& vp, float alpha) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& r = *impl_;
  const double before_ms = stats_.cpu_ms;
  const FrameState f = r.frame_state(snapshot, camera, vp, lighting_);
  r.upload_canopy(snapshot, stats_, camera, vp, r.culling(camera, vp, f, false));
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  r.draw_balloons(stats_, f, lighting_, alpha);  // front to back: the nearest layer of the ghost wins
  glDepthMask(GL_FALSE);
  r.draw_strings(stats_, f, lighting_, alpha);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  glUseProgram(0);
  stats_.cpu_ms = before_ms + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace lahaut::render
