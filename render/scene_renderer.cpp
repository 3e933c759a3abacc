#include "render/scene_renderer.hpp"

#include <epoxy/gl.h>

#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>

#include "render/assets.hpp"
#include "render/balloon_batch.hpp"
#include "render/curtain_mesh.hpp"
#include "render/gpu_mesh.hpp"
#include "render/procedural.hpp"
#include "render/render_error.hpp"
#include "render/shader_program.hpp"
#include "render/shadow_map.hpp"
#include "render/sky_box.hpp"
#include "render/string_batch.hpp"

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
MeshData generated_mesh(const char* relative, const char* what, MeshData (*fallback)()) {
  const fs::path path = asset_path(relative);
  if (!fs::exists(path)) {
    MeshData m = fallback();
    warn(std::string(what) + " mesh " + path.string() + " not found: drawing a " + m.source);
    return m;
  }
  return load_mesh(path);
}

Texture generated_texture(const char* relative, const char* what, Image (*fallback)()) {
  const fs::path path = asset_path(relative);
  if (!fs::exists(path)) {
    warn(std::string(what) + " texture " + path.string() + " not found: using a procedural one");
    return make_texture(fallback());
  }
  return make_texture(load_image(path));
}

Image procedural_grass() {
  return make_image(128, 128, [](float u, float v) {
    // Cheap value noise from a few sines: a mottled lawn, seamless on the unit square.
    const float k = 6.2831853f;
    const float n = 0.5f + 0.18f * std::sin(k * (3 * u + 2 * v)) + 0.14f * std::sin(k * (7 * u - 5 * v)) +
                    0.10f * std::sin(k * (13 * u + 11 * v)) + 0.08f * std::sin(k * (29 * u - 23 * v));
    return glm::vec3(0.30f + 0.10f * n, 0.52f + 0.16f * n, 0.18f + 0.06f * n);
  });
}

MeshData default_balloon() { return make_balloon(); }
MeshData low_balloon() { return make_balloon(12, 8); }
MeshData default_house() { return make_box_house(); }
MeshData default_pipe() { return make_pipe(); }

}  // namespace

struct SceneRenderer::Impl {
  RendererOptions options;
  Stage stage;
  ShaderProgram lit, pipe, balloon, shadow, shadow_instanced, line;
  std::optional<GpuMesh> house, pipe_mesh, ground;
  bool user_house = false;
  std::optional<BalloonBatch> balloons;
  StringBatch strings;
  CurtainMesh curtains;
  std::optional<SkyBox> sky;
  std::optional<ShadowMap> shadow_map;
  Texture ground_texture;
  PipeProfile profiles[2];
  std::string house_source, balloon_source;
  glm::vec3 ground_built{-1.0f};  // (height, size, -) the ground mesh was built for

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
};

SceneRenderer::SceneRenderer(const RendererOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.options = options;
  r.lit = ShaderProgram::from_assets("lit", "lit");
  r.pipe = ShaderProgram::from_assets("pipe", "lit");
  r.balloon = ShaderProgram::from_assets("balloon", "balloon");
  r.shadow = ShaderProgram::from_assets("shadow", "shadow");
  r.shadow_instanced = ShaderProgram::from_assets("shadow_instanced", "shadow");
  r.line = ShaderProgram::from_assets("line", "line");

  MeshData house = options.house_mesh.empty() ? generated_mesh("meshes/house.obj", "house", default_house)
                                              : load_mesh(options.house_mesh);
  r.user_house = !options.house_mesh.empty();
  r.house_source = house.source;
  r.house.emplace(house);

  MeshData balloon, balloon_low;
  if (options.balloon_mesh.empty()) {
    balloon = generated_mesh("meshes/balloon.obj", "balloon", default_balloon);
    balloon_low = generated_mesh("meshes/balloon_low.obj", "low balloon", low_balloon);
  } else {
    // A user's balloon: big sphere radius 1 at the origin is assumed, as for the generated one.
    balloon = load_mesh(options.balloon_mesh);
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

void SceneRenderer::set_pipe_profile(int pipe, const PipeProfile& radius_scale) {
  if (pipe < 0 || pipe > 1) return;
  for (int i = 0; i < kPipeRings; ++i)
    impl_->profiles[pipe][i] = std::isfinite(radius_scale[i]) ? std::clamp(radius_scale[i], 0.0f, 20.0f) : 1.0f;
}

const std::string& SceneRenderer::house_source() const { return impl_->house_source; }
const std::string& SceneRenderer::balloon_source() const { return impl_->balloon_source; }

void SceneRenderer::draw(const WorldSnapshot& snapshot, const Camera& camera, const Viewport& vp) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& r = *impl_;
  stats_ = FrameStats{};
  const Lighting& L = lighting_;
  const glm::vec3 sun = glm::normalize(L.towards_sun);

  GLint target_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);

  const glm::vec3 built{r.stage.ground_height, r.stage.ground_size, 0.0f};
  if (!r.ground || built != r.ground_built) {
    // The lawn runs on past the physics' slab towards the horizon (fog hides its edge).
    r.ground.emplace(make_ground(std::max(r.stage.ground_size, 1200.0f), r.stage.ground_height, 7.0f));
    r.ground_built = built;
  }

  const float pixels_per_unit =
      static_cast<float>(vp.height) / (2.0f * std::tan(glm::radians(camera.fov_y_deg) * 0.5f));
  r.balloons->upload(snapshot, stats_, camera.eye, pixels_per_unit, r.options.balloon_lod_pixels);
  r.strings.upload(snapshot, stats_);
  r.curtains.upload(snapshot, stats_);
  const glm::mat4 house_model = r.house_model(snapshot);

  // --- Shadow pass: the house and every balloon instance, from the sun.
  Bounds casters = house_bounds(snapshot);
  casters.add(canopy_bounds(snapshot));
  r.shadow_map->fit(casters, sun, r.stage.ground_height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  if (r.options.shadows) {
    r.shadow_map->begin();
    glDisable(GL_CULL_FACE);
    r.shadow.use();
    r.shadow.set("u_light_matrix", r.shadow_map->light_matrix());
    r.shadow.set("u_model", house_model);
    r.house->bind();
    for (size_t i = 0; i < r.house->parts().size(); ++i)
      if (!r.house->parts()[i].material.glass) r.house->draw_part(stats_, i);
    r.shadow_instanced.use();
    r.shadow_instanced.set("u_light_matrix", r.shadow_map->light_matrix());
    r.balloons->draw_shadow(stats_);
    r.shadow_map->end();
    stats_.shadow_draw_calls = stats_.draw_calls;
  }

  // --- Colour pass.
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  const glm::vec3 fog = r.sky->horizon_color();
  glClearColor(std::pow(fog.r, 1 / 2.2f), std::pow(fog.g, 1 / 2.2f), std::pow(fog.b, 1 / 2.2f), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);

  const float aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(1, vp.height));
  const glm::mat4 view = camera.view(), proj = camera.projection(aspect), view_proj = proj * view;
  r.shadow_map->bind_texture(kShadowUnit);
  r.sky->bind_cubemap(kSkyUnit);
  // A tone-mapped horizon: the fog colour in the same (display-linear) space as finish()'s.
  const auto common = [&](const ShaderProgram& p) {
    p.use();
    p.set("u_view_proj", view_proj);
    p.set("u_camera_pos", camera.eye);
    p.set("u_towards_sun", sun);
    p.set("u_sun_color", L.sun_color);
    p.set("u_sky_ambient", L.sky_ambient);
    p.set("u_ground_ambient", L.ground_ambient);
    p.set("u_light_matrix", r.shadow_map->light_matrix());
    p.set("u_shadow_map", kShadowUnit);
    p.set("u_shadows_on", r.options.shadows ? 1 : 0);
    p.set("u_shadow_texel", 1.0f / static_cast<float>(r.shadow_map->size()));
    p.set("u_shadow_world_texel", r.shadow_map->world_texel());
    p.set("u_shadow_softness", std::max(1.5f, L.shadow_softness / r.shadow_map->world_texel()));
    p.set("u_fog_color", fog);
    p.set("u_fog_density", L.fog_density);
    p.set("u_exposure", L.exposure);
  };
  const auto material = [&](const ShaderProgram& p, const Material& m, const Texture* tex, int mode) {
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
  };

  // Ground.
  common(r.lit);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  r.lit.set("u_model", glm::mat4(1.0f));
  r.lit.set("u_two_sided", 0);
  material(r.lit, r.ground->parts()[0].material, &r.ground_texture, 3);
  r.ground->bind();
  r.ground->draw_all(stats_);

  // House, opaque parts (drawn two-sided: generated and user meshes may be open).
  glDisable(GL_CULL_FACE);
  r.lit.set("u_model", house_model);
  r.house->bind();
  for (size_t i = 0; i < r.house->parts().size(); ++i) {
    const MeshPart& part = r.house->parts()[i];
    if (part.material.glass) continue;
    material(r.lit, part.material, r.house->texture(i), 0);
    r.house->draw_part(stats_, i);
  }

  // Exhaust pipes: unit cylinders turned from +y to -z, scaled per ring by their profiles.
  common(r.pipe);
  r.pipe.set("u_two_sided", 1);
  material(r.pipe, r.pipe_mesh->parts()[0].material, r.pipe_mesh->texture(0), 0);
  r.pipe_mesh->bind();
  for (int k = 0; k < 2; ++k) {
    glm::mat4 m = glm::translate(house_model, kPipeBase[k]);
    m = glm::rotate(m, glm::radians(-90.0f), glm::vec3(1, 0, 0));
    m = glm::scale(m, glm::vec3(kPipeRadius, kPipeLength, kPipeRadius));
    r.pipe.set("u_model", m);
    r.pipe.set_array("u_radius_profile[0]", r.profiles[k].data(), kPipeRings);
    r.pipe_mesh->draw_all(stats_);
  }

  // Balloons: one instanced draw.
  glEnable(GL_CULL_FACE);
  common(r.balloon);
  r.balloons->draw(stats_);

  // Curtains: one deforming mesh, both sides lit.
  glDisable(GL_CULL_FACE);
  common(r.lit);
  r.lit.set("u_model", glm::mat4(1.0f));
  r.lit.set("u_two_sided", 1);
  Material cloth;
  cloth.color = {0.85f, 0.42f, 0.38f};
  cloth.specular = 0.02f;
  material(r.lit, cloth, nullptr, 2);
  r.curtains.draw(stats_);

  // Sky where nothing was drawn.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  r.sky->draw(stats_, view, proj, sun);
  glDepthFunc(GL_LESS);

  // Strings: one batch of lines, a little transparent (thin, pale), over the sky.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  common(r.line);
  r.line.set("u_color", glm::vec3(0.70f, 0.68f, 0.62f));
  r.line.set("u_alpha", 0.45f);
  r.strings.draw(stats_);

  // Window glass, blended over what is behind it (curtains).
  common(r.lit);
  r.lit.set("u_model", house_model);
  r.lit.set("u_two_sided", 1);
  r.house->bind();
  for (size_t i = 0; i < r.house->parts().size(); ++i) {
    const MeshPart& part = r.house->parts()[i];
    if (!part.material.glass) continue;
    material(r.lit, part.material, r.house->texture(i), 1);
    r.house->draw_part(stats_, i);
  }
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  glUseProgram(0);
  glActiveTexture(GL_TEXTURE0);

  stats_.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace lahaut::render
