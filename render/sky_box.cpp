#include "render/sky_box.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "asset_io/asset_paths.hpp"
#include "render/render_error.hpp"

namespace lahaut::render {

namespace {

float srgb_to_linear(uint8_t v) {
  const float c = v / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Mean linear colour of a band of rows of a side face (rows as fractions from the top).
glm::vec3 band_mean(const assets::Image& img, float from, float to) {
  glm::vec3 sum(0.0f);
  int n = 0;
  for (int y = static_cast<int>(from * img.height); y < static_cast<int>(to * img.height); ++y)
    for (int x = 0; x < img.width; x += 4) {
      const uint8_t* p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      sum += glm::vec3(srgb_to_linear(p[0]), srgb_to_linear(p[1]), srgb_to_linear(p[2]));
      ++n;
    }
  return n > 0 ? sum / static_cast<float>(n) : glm::vec3(0.7f, 0.8f, 0.95f);
}

}  // namespace

glm::vec3 procedural_sky(const glm::vec3& dir) {
  const float h = dir.y;
  const glm::vec3 zenith{0.10f, 0.30f, 0.80f}, horizon{0.62f, 0.78f, 0.95f}, below{0.45f, 0.52f, 0.55f};
  if (h >= 0.0f) return glm::mix(horizon, zenith, std::pow(h, 0.55f));
  return glm::mix(horizon, below, std::min(1.0f, -h * 4.0f));
}

SkyBox::SkyBox() {
  static const char* kFaces[6] = {"px", "nx", "py", "ny", "pz", "nz"};
  std::array<assets::Image, 6> faces;
  bool all = true;
  for (int i = 0; i < 6; ++i) {
    const auto path = assets::asset_path(std::string("textures/sky_") + kFaces[i] + ".png");
    if (!std::filesystem::exists(path)) {
      all = false;
      break;
    }
    faces[i] = assets::load_image(path);
  }
  if (all) {
    for (int i = 1; i < 6; ++i)
      if (faces[i].width != faces[0].width || faces[i].height != faces[0].height || faces[i].width != faces[i].height)
        throw RenderError("sky cubemap faces in " + assets::asset_path("textures").string() +
                          " must be square and of one size");
    // Side faces (+x, -x, +z, -z): the rows just above the middle are the horizon.
    horizon_ = 0.25f * (band_mean(faces[0], 0.40f, 0.50f) + band_mean(faces[1], 0.40f, 0.50f) +
                        band_mean(faces[4], 0.40f, 0.50f) + band_mean(faces[5], 0.40f, 0.50f));
    zenith_ = band_mean(faces[2], 0.4f, 0.6f);
  } else {
    assets::warn("sky cubemap " + assets::asset_path("textures/sky_*.png").string() + " not found: drawing a procedural sky");
    faces = assets::make_cube_faces(64, [](const glm::vec3& d) {
      const glm::vec3 c = procedural_sky(d);
      // Faces are stored sRGB-encoded, as the files would be.
      return glm::vec3(std::pow(c.r, 1 / 2.2f), std::pow(c.g, 1 / 2.2f), std::pow(c.b, 1 / 2.2f));
    });
    horizon_ = procedural_sky({0, 0.02f, 1});
    zenith_ = procedural_sky({0, 1, 0});
    procedural_ = true;
  }
  cubemap_ = make_cubemap(faces, true);
  program_ = ShaderProgram::from_assets("sky", "sky");
  glGenVertexArrays(1, &vao_);
}

SkyBox::~SkyBox() { glDeleteVertexArrays(1, &vao_); }

void SkyBox::draw(FrameStats& stats, const glm::mat4& view, const glm::mat4& projection,
                  const glm::vec3& towards_sun) const {
  glm::mat4 rot = view;
  rot[3] = glm::vec4(0, 0, 0, 1);
  program_.use();
  program_.set("u_inv_view_proj", glm::inverse(projection * rot));
  program_.set("u_sun_dir", towards_sun);
  program_.set("u_sky", 0);
  cubemap_.bind(0);
  glBindVertexArray(vao_);
  gl::draw_arrays(stats, GL_TRIANGLES, 0, 3);
}

}  // namespace lahaut::render
