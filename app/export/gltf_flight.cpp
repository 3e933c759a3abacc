// The glTF scene of a flight. Every number is scaled to metres here (positions, mesh vertices,
// node scales, camera planes), so readers need no root transform, and skinned meshes sit at the
// root as glTF wants them (their node transform would be ignored). Animation keys are the
// recorded frames' times; one "flight" animation holds every channel, so three.js sees one
// clip and Blender one action per object.
#include "export/gltf_flight.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <map>
#include <sstream>

#include "asset_io/asset_error.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/procedural.hpp"
#include "export/gltf_buffer.hpp"

namespace lahaut::exporter {

namespace {

namespace fs = std::filesystem;
using Target = GltfBuffer::Target;

// The sun as the renderer lights the scene (render/lighting.hpp): from high front left, warm.
const glm::vec3 kTowardsSun = glm::normalize(glm::vec3(-0.45f, 0.82f, 0.50f));
const glm::vec3 kSunColor{1.0f, 0.946f, 0.857f};  // (2.8, 2.65, 2.4) over its largest channel
constexpr double kSunLux = 3.0;
// The renderer's cloth and string colours (render/scene_renderer.cpp).
const glm::vec3 kCurtainColor{0.85f, 0.42f, 0.38f}, kStringColor{0.70f, 0.68f, 0.62f};
constexpr int kStringsPerSkin = 2000;  // joints of one skin stay addressable by unsigned short

std::vector<double> d3(const glm::vec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> d4(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

// Blinn-Phong's shininess as a PBR roughness (the usual sqrt(2 / (n + 2))).
double roughness_of(float shininess) { return std::clamp(std::sqrt(2.0 / (std::max(1.0f, shininess) + 2.0)), 0.05, 1.0); }

std::string mime_of(const std::vector<unsigned char>& b) {
  if (b.size() > 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image/png";
  if (b.size() > 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
  return "";
}

// A quaternion turning -z (where glTF cameras and lights point) onto `forward`, +y towards up.
glm::quat look_rotation(const glm::vec3& forward, const glm::vec3& up_hint) {
  const glm::vec3 z = -glm::normalize(forward);
  glm::vec3 x = glm::cross(up_hint, z);
  if (glm::length(x) < 1e-6f) x = glm::cross(glm::vec3(0, 0, 1), z);
  x = glm::normalize(x);
  const glm::vec3 y = glm::cross(z, x);
  return glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
}

class Writer {
 public:
  Writer(const Flight& f, const ExportMeshes& me, const WriteOptions& o)
      : f_(f), me_(me), o_(o), buf_(m_), s_(static_cast<float>(o.scale)) {}

  tinygltf::Model build(GltfStats& st) {
    m_.asset.version = "2.0";
    m_.asset.generator = "Lahaut " + o_.version + " (lahaut export)";
    asset_extras();
    times_ = times_accessor(f_.times);
    std::vector<double> canopy;
    for (int k : f_.canopy_frames) canopy.push_back(f_.times[static_cast<size_t>(k)]);
    canopy_times_ = canopy.size() == f_.times.size() ? times_ : times_accessor(canopy);
    anim_.name = "flight";
    sampler_ = texture_sampler();
    house();
    ground();
    balloons(st);
    strings(st);
    curtains(st);
    birds(st);
    camera();
    sun();
    if (!anim_.channels.empty()) m_.animations.push_back(std::move(anim_));
    tinygltf::Scene scene;
    scene.name = f_.scene;
    scene.nodes = roots_;
    m_.scenes.push_back(std::move(scene));
    m_.defaultScene = 0;
    st.nodes = static_cast<int>(m_.nodes.size());
    st.frames = static_cast<int>(f_.times.size());
    st.canopy_frames = static_cast<int>(f_.canopy_frames.size());
    st.buffer_bytes = m_.buffers[0].data.size();
    return std::move(m_);
  }

 private:
  glm::vec3 sc(const glm::vec3& v) const { return v * s_; }

  void asset_extras() {
    tinygltf::Value::Object x;
    x["scene"] = tinygltf::Value(f_.scene);
    x["seed"] = tinygltf::Value(std::to_string(f_.seed));  // a string: 64-bit seeds do not fit a double
    x["backend"] = tinygltf::Value(f_.backend);
    x["lahaut_version"] = tinygltf::Value(o_.version);
    x["fps"] = tinygltf::Value(o_.fps);
    x["frames"] = tinygltf::Value(static_cast<int>(f_.times.size()));
    x["metres_per_scene_unit"] = tinygltf::Value(o_.scale);
    x["start_time"] = tinygltf::Value(f_.start_time);  // the simulated time of frame 0
    m_.asset.extras = tinygltf::Value(x);
  }

  int times_accessor(const std::vector<double>& t) {
    std::vector<float> v(t.begin(), t.end());
    return buf_.scalars(v, true);
  }

  int add_node(tinygltf::Node n, bool root) {
    m_.nodes.push_back(std::move(n));
    const int i = static_cast<int>(m_.nodes.size()) - 1;
    if (root) roots_.push_back(i);
    return i;
  }

  void channel(int node, const char* path, int input, int output, const char* interpolation = "LINEAR") {
    tinygltf::AnimationSampler sm;
    sm.input = input;
    sm.output = output;
    sm.interpolation = interpolation;
    anim_.samplers.push_back(std::move(sm));
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim_.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    anim_.channels.push_back(std::move(c));
  }

  // A translation channel, or none where the values never change (a constant keeps the node's
  // rest translation, which is the first value).
  void translation(int node, const std::vector<glm::vec3>& v, int input) {
    if (std::all_of(v.begin(), v.end(), [&](const glm::vec3& p) { return p == v[0]; })) return;
    std::vector<glm::vec3> out(v.size());
    std::transform(v.begin(), v.end(), out.begin(), [&](const glm::vec3& p) { return sc(p); });
    channel(node, "translation", input, buf_.vec3(out, Target::kNone, false));
  }

  void rotation(int node, std::vector<glm::quat> q, int input) {
    if (std::all_of(q.begin(), q.end(), [&](const glm::quat& r) { return r == q[0]; })) return;
    // Neighbouring keys in the same hemisphere: linear interpolation takes the short way.
    for (size_t k = 1; k < q.size(); ++k)
      if (glm::dot(q[k - 1], q[k]) < 0.0f) q[k] = -q[k];
    channel(node, "rotation", input, buf_.quat(q));
  }

  int texture_sampler() {
    tinygltf::Sampler sm;
    sm.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sm.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    sm.wrapS = sm.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
    m_.samplers.push_back(sm);
    return 0;
  }

  // An image file embedded as it is (PNG or JPEG, what every importer reads); -1 for another
  // format, which then leaves the material its flat colour.
  int texture(const fs::path& file) {
    if (auto it = textures_.find(file.string()); it != textures_.end()) return it->second;
    std::ifstream in(file, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string mime = mime_of(bytes);
    int index = -1;
    if (mime.empty()) {
      assets::warn("texture " + file.string() + " is neither PNG nor JPEG: exported as its material's flat colour");
    } else {
      tinygltf::Image img;
      img.name = file.stem().string();
      img.mimeType = mime;
      img.bufferView = buf_.bytes(bytes);
      m_.images.push_back(std::move(img));
      tinygltf::Texture t;
      t.source = static_cast<int>(m_.images.size()) - 1;
      t.sampler = sampler_;
      m_.textures.push_back(t);
      index = static_cast<int>(m_.textures.size()) - 1;
    }
    textures_[file.string()] = index;
    return index;
  }

  int material(const std::string& name, const glm::vec3& color, float opacity, float shininess, int tex, bool blend,
               bool double_sided) {
    tinygltf::Material g;
    g.name = name;
    const glm::vec3 c = tex >= 0 ? glm::vec3(1.0f) : glm::clamp(color, 0.0f, 1.0f);
    g.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, std::clamp(opacity, 0.0f, 1.0f)};
    g.pbrMetallicRoughness.metallicFactor = 0.0;
    g.pbrMetallicRoughness.roughnessFactor = roughness_of(shininess);
    if (tex >= 0) g.pbrMetallicRoughness.baseColorTexture.index = tex;
    if (blend) g.alphaMode = "BLEND";
    g.doubleSided = double_sided;
    m_.materials.push_back(std::move(g));
    return static_cast<int>(m_.materials.size()) - 1;
  }

  int material(const assets::Material& mat, bool double_sided) {
    const int tex = mat.texture.empty() ? -1 : texture(mat.texture);
    return material(mat.name.empty() ? "material" : mat.name, mat.color, mat.opacity, mat.shininess, tex,
                    mat.glass || mat.opacity < 1.0f, double_sided);
  }

  struct Attributes {
    int position = -1, normal = -1, uv = -1;
  };

  Attributes attributes(const assets::MeshData& d, float k) {
    std::vector<glm::vec3> p, n;
    std::vector<glm::vec2> uv;
    for (const assets::Vertex& v : d.vertices) {
      p.push_back(v.position * k);
      const float len = glm::length(v.normal);
      n.push_back(len > 1e-12f && std::isfinite(len) ? v.normal / len : glm::vec3(0, 1, 0));
      uv.push_back({v.uv.x, 1.0f - v.uv.y});  // OBJ's v runs up, glTF's down
    }
    return {buf_.vec3(p, Target::kVertices, true), buf_.vec3(n, Target::kVertices, false), buf_.vec2(uv, Target::kVertices)};
  }

  tinygltf::Primitive primitive(const Attributes& a, int indices, int mat) {
    tinygltf::Primitive pr;
    pr.attributes["POSITION"] = a.position;
    pr.attributes["NORMAL"] = a.normal;
    if (a.uv >= 0) pr.attributes["TEXCOORD_0"] = a.uv;
    pr.indices = indices;
    pr.material = mat;
    pr.mode = TINYGLTF_MODE_TRIANGLES;
    return pr;
  }

  // One primitive per part, all on the same vertices; `materials` per part.
  int mesh(const std::string& name, const assets::MeshData& d, const Attributes& a, const std::vector<int>& materials,
           const std::vector<int>& part_indices) {
    tinygltf::Mesh g;
    g.name = name;
    for (size_t i = 0; i < d.parts.size(); ++i)
      if (d.parts[i].index_count > 0) g.primitives.push_back(primitive(a, part_indices[i], materials[i]));
    m_.meshes.push_back(std::move(g));
    return static_cast<int>(m_.meshes.size()) - 1;
  }

  std::vector<int> part_indices(const assets::MeshData& d) {
    std::vector<int> out;
    for (const assets::MeshPart& p : d.parts) {
      if (p.index_count == 0) {
        out.push_back(-1);
        continue;
      }
      const auto first = d.indices.begin() + p.first_index;
      out.push_back(buf_.indices(std::vector<uint32_t>(first, first + p.index_count)));
    }
    return out;
  }

  void house() {
    const assets::MeshData& d = me_.house;
    std::vector<int> mats;
    for (const assets::MeshPart& p : d.parts) mats.push_back(material(p.material, true));
    tinygltf::Node n;
    n.name = "house";
    n.mesh = mesh("house", d, attributes(d, s_), mats, part_indices(d));
    n.translation = d3(sc(f_.house[0]));
    const int node = add_node(std::move(n), true);
    translation(node, f_.house, times_);
    pipes(node);
  }

  // The exhaust pipes at their rest size on the back wall (the animation layer's [exhaust]
  // placement), children of the house: their swelling and bell are not exported.
  void pipes(int house_node) {
    const assets::MeshData& d = me_.pipe;
    std::vector<int> mats;
    for (const assets::MeshPart& p : d.parts) mats.push_back(material(p.material, true));
    const int mesh_index = mesh("pipe", d, attributes(d, 1.0f), mats, part_indices(d));
    for (size_t k = 0; k < pipes_.size(); ++k) {
      tinygltf::Node n;
      n.name = "pipe_" + std::to_string(k);
      n.mesh = mesh_index;
      n.translation = d3(sc(pipes_[k].base));
      n.rotation = d4(glm::quat(glm::vec3(0, 1, 0), glm::normalize(pipes_[k].axis)));
      n.scale = {pipes_[k].radius * s_, pipes_[k].length * s_, pipes_[k].radius * s_};
      // The node first: adding it may move m_.nodes, so the house's node is looked up after.
      const int pipe = add_node(std::move(n), false);
      m_.nodes[static_cast<size_t>(house_node)].children.push_back(pipe);
    }
  }

  // The lawn, running on past the physics' slab towards the horizon as the renderer draws it.
  void ground() {
    assets::MeshData d = assets::make_ground(std::max(f_.ground_size, 1200.0f), f_.ground_height, 7.0f);
    const fs::path tex = assets::asset_path("textures/ground.png");
    if (!d.parts.empty() && fs::exists(tex)) d.parts[0].material.texture = tex;
    std::vector<int> mats;
    for (const assets::MeshPart& p : d.parts) mats.push_back(material(p.material, false));
    tinygltf::Node n;
    n.name = "ground";
    n.mesh = mesh("ground", d, attributes(d, s_), mats, part_indices(d));
    add_node(std::move(n), true);
  }

  // One node per balloon on one mesh per colour (the same vertex and index accessors): a
  // colour is a material, and a glTF material belongs to a mesh's primitive.
  void balloons(GltfStats& st) {
    const assets::MeshData& d = me_.balloon;
    const Attributes a = attributes(d, 1.0f);
    const std::vector<int> idx = part_indices(d);
    std::map<std::tuple<float, float, float>, int> by_colour;
    int index = 0;
    for (const BalloonTrack& t : f_.balloons) {
      if (t.position.empty()) continue;
      const auto key = std::make_tuple(t.color.r, t.color.g, t.color.b);
      auto it = by_colour.find(key);
      if (it == by_colour.end()) {
        const std::string name = "balloon_" + std::to_string(by_colour.size());
        const std::vector<int> mats(d.parts.size(), material(name, t.color, 1.0f, 48.0f, -1, false, false));
        it = by_colour.emplace(key, mesh(name, d, a, mats, idx)).first;
      }
      tinygltf::Node n;
      n.name = "balloon_" + std::to_string(index++);
      n.mesh = it->second;
      const size_t shown = static_cast<size_t>(std::max(0, t.first));
      n.translation = d3(sc(t.position[std::min(shown, t.position.size() - 1)]));
      n.rotation = d4(t.orientation[std::min(shown, t.orientation.size() - 1)]);
      const float r = t.radius * s_;
      const bool always = t.first <= 0 && t.last >= static_cast<int>(f_.canopy_frames.size()) - 1;
      n.scale = always ? std::vector<double>{r, r, r} : std::vector<double>{0.0, 0.0, 0.0};
      const int node = add_node(std::move(n), true);
      translation(node, t.position, canopy_times_);
      rotation(node, t.orientation, canopy_times_);
      if (!always) {
        std::vector<glm::vec3> scale;
        for (size_t k = 0; k < f_.canopy_frames.size(); ++k)
          scale.push_back(t.present(static_cast<int>(k)) ? glm::vec3(r) : glm::vec3(0.0f));
        channel(node, "scale", canopy_times_, buf_.vec3(scale, Target::kNone, false), "STEP");
      }
      ++st.balloons;
    }
  }

  // The strings: a tube of kStringSides around each string point, each ring bound (weight 1) to
  // that point's joint; the joints carry the points' positions. Groups of kStringsPerSkin
  // strings share a mesh and a skin. Where its balloon is not in the world, a string's points
  // all sit at its knot: the tube collapses to nothing there.
  void strings(GltfStats& st) {
    std::vector<const BalloonTrack*> kept;
    for (const BalloonTrack& t : f_.balloons)
      if (t.keep_string && !t.position.empty() && !t.string.empty()) kept.push_back(&t);
    if (kept.empty()) return;
    const int mat = material("string", kStringColor, 1.0f, 8.0f, -1, false, false);
    tinygltf::Node group;
    group.name = "string_joints";
    const int group_node = add_node(std::move(group), true);
    for (size_t first = 0; first < kept.size(); first += kStringsPerSkin) {
      const size_t last = std::min(kept.size(), first + kStringsPerSkin);
      string_group(std::vector<const BalloonTrack*>(kept.begin() + first, kept.begin() + last), mat, group_node,
                   static_cast<int>(first / kStringsPerSkin));
    }
    st.strings = static_cast<int>(kept.size());
  }

  // The points of a string at every canopy frame, collapsed onto the knot where it is absent.
  std::vector<glm::vec3> string_frames(const BalloonTrack& t) const {
    const size_t n = static_cast<size_t>(f_.string_points), frames = f_.canopy_frames.size();
    std::vector<glm::vec3> out(t.string.begin(), t.string.begin() + static_cast<long>(n * frames));
    for (size_t k = 0; k < frames; ++k)
      if (!t.present(static_cast<int>(k))) {
        const glm::vec3 knot = out[k * n + n - 1];
        std::fill(out.begin() + static_cast<long>(k * n), out.begin() + static_cast<long>(k * n + n), knot);
      }
    return out;
  }

  void string_group(const std::vector<const BalloonTrack*>& tracks, int mat, int group_node, int g) {
    const int n = f_.string_points, sides = kStringSides;
    const size_t frames = f_.canopy_frames.size();
    std::vector<glm::vec3> pos, nor;
    std::vector<uint16_t> joints;
    std::vector<glm::vec4> weights;
    std::vector<uint32_t> idx;
    std::vector<float> ibm;
    tinygltf::Skin skin;
    skin.name = "strings_" + std::to_string(g);
    for (size_t si = 0; si < tracks.size(); ++si) {
      const std::vector<glm::vec3> pts = string_frames(*tracks[si]);
      const size_t bind = static_cast<size_t>(std::max(0, tracks[si]->first));  // first frame it is there
      for (int k = 0; k < n; ++k) {
        const uint16_t joint = static_cast<uint16_t>(si * n + k);
        const glm::vec3 p = sc(pts[bind * n + k]);
        tinygltf::Node jn;
        jn.name = "string_" + std::to_string(g * kStringsPerSkin + si) + "_" + std::to_string(k);
        jn.translation = d3(p);
        const int jnode = add_node(std::move(jn), false);
        m_.nodes[static_cast<size_t>(group_node)].children.push_back(jnode);
        skin.joints.push_back(jnode);
        std::vector<glm::vec3> path(frames);
        for (size_t f = 0; f < frames; ++f) path[f] = pts[f * n + k];
        translation(jnode, path, canopy_times_);
        const glm::mat4 inv = glm::translate(glm::mat4(1.0f), -p);
        ibm.insert(ibm.end(), &inv[0][0], &inv[0][0] + 16);
        const auto base = static_cast<uint32_t>(pos.size());
        for (int j = 0; j < sides; ++j) {
          const float a = 6.2831853f * static_cast<float>(j) / sides;
          const glm::vec3 out{std::cos(a), 0.0f, std::sin(a)};
          pos.push_back(p + out * (kStringRadius * s_));
          nor.push_back(out);
          joints.insert(joints.end(), {joint, 0, 0, 0});
          weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
        }
        if (k + 1 < n)
          for (int j = 0; j < sides; ++j) {
            const uint32_t a = base + j, b = base + (j + 1) % sides, c = a + sides, d = b + sides;
            idx.insert(idx.end(), {a, c, b, b, c, d});
          }
      }
    }
    add_skinned("strings_" + std::to_string(g), std::move(skin), ibm, pos, nor, {}, joints, weights, idx, mat);
  }

  // A skinned mesh (strings, curtains) and its node: the skin with its inverse bind matrices, one
  // triangle primitive (uv only where given), written to the buffer in this order.
  void add_skinned(const std::string& name, tinygltf::Skin skin, const std::vector<float>& ibm,
                   const std::vector<glm::vec3>& pos, const std::vector<glm::vec3>& nor,
                   const std::vector<glm::vec2>& uv, const std::vector<uint16_t>& joints,
                   const std::vector<glm::vec4>& weights, const std::vector<uint32_t>& idx, int mat) {
    skin.inverseBindMatrices = buf_.mat4(ibm);
    m_.skins.push_back(std::move(skin));
    tinygltf::Mesh mesh;
    mesh.name = name;
    tinygltf::Primitive pr;
    pr.attributes["POSITION"] = buf_.vec3(pos, Target::kVertices, true);
    pr.attributes["NORMAL"] = buf_.vec3(nor, Target::kVertices, false);
    if (!uv.empty()) pr.attributes["TEXCOORD_0"] = buf_.vec2(uv, Target::kVertices);
    pr.attributes["JOINTS_0"] = buf_.joints(joints);
    pr.attributes["WEIGHTS_0"] = buf_.vec4(weights, Target::kVertices);
    pr.indices = buf_.indices(idx);
    pr.material = mat;
    pr.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(std::move(pr));
    m_.meshes.push_back(std::move(mesh));
    tinygltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(m_.meshes.size()) - 1;
    node.skin = static_cast<int>(m_.skins.size()) - 1;
    add_node(std::move(node), true);
  }

  // A curtain: its grid of particles as vertices (frame 0's positions and normals), each bound
  // to the joint that carries its particle.
  void curtains(GltfStats& st) {
    for (size_t c = 0; c < f_.curtains.size(); ++c) {
      const CurtainTrack& t = f_.curtains[c];
      const size_t per = static_cast<size_t>(t.rows) * t.cols;
      if (t.rows < 2 || t.cols < 2 || t.points.size() < per * f_.times.size()) continue;
      const int mat = material("curtain", kCurtainColor, 1.0f, 4.0f, -1, false, true);
      tinygltf::Node group;
      group.name = "curtain_" + std::to_string(c) + "_joints";
      const int group_node = add_node(std::move(group), true);
      tinygltf::Skin skin;
      skin.name = "curtain_" + std::to_string(c);
      std::vector<glm::vec3> pos, nor;
      std::vector<glm::vec2> uv;
      std::vector<uint16_t> joints;
      std::vector<glm::vec4> weights;
      std::vector<float> ibm;
      const auto at = [&](int r, int k) {
        return t.points[static_cast<size_t>(std::clamp(r, 0, t.rows - 1)) * t.cols + std::clamp(k, 0, t.cols - 1)];
      };
      for (int r = 0; r < t.rows; ++r)
        for (int k = 0; k < t.cols; ++k) {
          const size_t i = static_cast<size_t>(r) * t.cols + k;
          const glm::vec3 p = sc(t.points[i]);
          tinygltf::Node jn;
          jn.name = skin.name + "_" + std::to_string(i);
          jn.translation = d3(p);
          const int jnode = add_node(std::move(jn), false);
          m_.nodes[static_cast<size_t>(group_node)].children.push_back(jnode);
          skin.joints.push_back(jnode);
          std::vector<glm::vec3> path(f_.times.size());
          for (size_t f = 0; f < path.size(); ++f) path[f] = t.points[f * per + i];
          translation(jnode, path, times_);
          const glm::mat4 inv = glm::translate(glm::mat4(1.0f), -p);
          ibm.insert(ibm.end(), &inv[0][0], &inv[0][0] + 16);
          pos.push_back(p);
          const glm::vec3 nrm = glm::cross(at(r + 1, k) - at(r - 1, k), at(r, k + 1) - at(r, k - 1));
          nor.push_back(glm::length(nrm) > 1e-9f ? glm::normalize(nrm) : glm::vec3(0, 0, 1));
          uv.push_back({static_cast<float>(k) / (t.cols - 1), static_cast<float>(r) / (t.rows - 1)});
          joints.insert(joints.end(), {static_cast<uint16_t>(i), 0, 0, 0});
          weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
        }
      std::vector<uint32_t> idx;
      for (int r = 0; r + 1 < t.rows; ++r)
        for (int k = 0; k + 1 < t.cols; ++k) {
          const uint32_t a = static_cast<uint32_t>(r * t.cols + k), b = a + static_cast<uint32_t>(t.cols);
          idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
      add_skinned("curtain_" + std::to_string(c), std::move(skin), ibm, pos, nor, uv, joints, weights, idx, mat);
      ++st.curtains;
    }
  }

  // The bird: the mean of its two poses, with the wings-up and wings-down poses as morph
  // targets; a bird's flap f weighs them (1 - f, f), so it shows (1 - f) up + f down as the
  // renderer blends them.
  int bird_mesh() {
    const assets::MeshData &up = me_.bird_up, &down = me_.bird_down;
    std::vector<glm::vec3> base, nbase, dup, ddown, nup, ndown;
    for (size_t i = 0; i < up.vertices.size(); ++i) {
      const glm::vec3 mid = 0.5f * (up.vertices[i].position + down.vertices[i].position);
      const glm::vec3 nmid = 0.5f * (up.vertices[i].normal + down.vertices[i].normal);
      const glm::vec3 nm = glm::length(nmid) > 1e-6f ? glm::normalize(nmid) : glm::vec3(0, 1, 0);
      base.push_back(mid);
      nbase.push_back(nm);
      dup.push_back(up.vertices[i].position - mid);
      ddown.push_back(down.vertices[i].position - mid);
      nup.push_back(up.vertices[i].normal - nm);
      ndown.push_back(down.vertices[i].normal - nm);
    }
    assets::Material mat = up.parts.empty() ? assets::Material{} : up.parts[0].material;
    tinygltf::Mesh mesh;
    mesh.name = "bird";
    tinygltf::Primitive pr;
    pr.attributes["POSITION"] = buf_.vec3(base, Target::kVertices, true);
    pr.attributes["NORMAL"] = buf_.vec3(nbase, Target::kVertices, false);
    pr.targets.push_back({{"POSITION", buf_.vec3(dup, Target::kVertices, true)},
                          {"NORMAL", buf_.vec3(nup, Target::kVertices, false)}});
    pr.targets.push_back({{"POSITION", buf_.vec3(ddown, Target::kVertices, true)},
                          {"NORMAL", buf_.vec3(ndown, Target::kVertices, false)}});
    pr.indices = buf_.indices(up.indices);
    pr.material = material(mat.name.empty() ? "bird" : mat.name, mat.color, 1.0f, mat.shininess, -1, false, true);
    pr.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(std::move(pr));
    mesh.weights = {1.0, 0.0};
    tinygltf::Value::Array names{tinygltf::Value(std::string("wings_up")), tinygltf::Value(std::string("wings_down"))};
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    mesh.extras = tinygltf::Value(extras);
    m_.meshes.push_back(std::move(mesh));
    return static_cast<int>(m_.meshes.size()) - 1;
  }

  void birds(GltfStats& st) {
    if (f_.birds.empty()) return;
    const int mesh = bird_mesh();
    for (size_t b = 0; b < f_.birds.size(); ++b) {
      const BirdTrack& t = f_.birds[b];
      if (t.position.empty()) continue;
      tinygltf::Node n;
      n.name = "bird_" + std::to_string(b);
      n.mesh = mesh;
      n.translation = d3(sc(t.position[0]));
      n.rotation = d4(t.orientation[0]);
      n.scale = {t.scale * s_, t.scale * s_, t.scale * s_};
      n.weights = {1.0 - t.flap[0], t.flap[0]};
      const int node = add_node(std::move(n), true);
      translation(node, t.position, times_);
      rotation(node, t.orientation, times_);
      std::vector<float> w;
      for (float f : t.flap) w.insert(w.end(), {1.0f - f, f});
      channel(node, "weights", times_, buf_.scalars(w, false));
      ++st.birds;
    }
  }

  // The default camera, framing every frame anew as `lahaut render` does; its planes are frame
  // 0's (glTF does not animate them), far enough for the whole flight.
  void camera() {
    const CameraPose& c = f_.camera.front();
    tinygltf::Camera cam;
    cam.name = "default";
    cam.type = "perspective";
    cam.perspective.yfov = c.fov_y_deg * 3.14159265358979 / 180.0;
    cam.perspective.aspectRatio = c.aspect;
    float far_plane = c.far_plane;
    for (const CameraPose& p : f_.camera) far_plane = std::max(far_plane, p.far_plane);
    cam.perspective.znear = c.near_plane * s_;
    cam.perspective.zfar = far_plane * s_;
    m_.cameras.push_back(cam);
    std::vector<glm::vec3> eye;
    std::vector<glm::quat> turn;
    for (const CameraPose& p : f_.camera) {
      eye.push_back(p.eye);
      turn.push_back(look_rotation(p.target - p.eye, glm::vec3(0, 1, 0)));
    }
    tinygltf::Node n;
    n.name = "camera";
    n.camera = 0;
    n.translation = d3(sc(eye[0]));
    n.rotation = d4(turn[0]);
    const int node = add_node(std::move(n), true);
    translation(node, eye, times_);
    rotation(node, turn, times_);
  }

  void sun() {
    tinygltf::Light l;
    l.name = "sun";
    l.type = "directional";
    l.color = {kSunColor.r, kSunColor.g, kSunColor.b};
    l.intensity = kSunLux;
    m_.lights.push_back(l);
    tinygltf::Node n;
    n.name = "sun";
    n.rotation = d4(look_rotation(-kTowardsSun, glm::vec3(0, 1, 0)));
    tinygltf::Value::Object ext;
    ext["light"] = tinygltf::Value(0);
    n.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
    add_node(std::move(n), true);
  }

 public:
  struct Pipe {
    glm::vec3 base, axis;
    float radius, length;
  };
  std::vector<Pipe> pipes_;  // house frame

 private:
  const Flight& f_;
  const ExportMeshes& me_;
  const WriteOptions& o_;
  tinygltf::Model m_;
  GltfBuffer buf_;
  float s_;
  tinygltf::Animation anim_;
  std::vector<int> roots_;
  std::map<std::string, int> textures_;
  int times_ = -1, canopy_times_ = -1, sampler_ = 0;
};

}  // namespace

std::vector<unsigned char> write_gltf(const Flight& flight, const ExportMeshes& meshes, const WriteOptions& options,
                                      GltfStats* stats) {
  Writer w(flight, meshes, options);
  for (const FlightPipe& p : flight.pipes) w.pipes_.push_back({p.base, p.axis, p.radius, p.length});
  GltfStats st;
  tinygltf::Model model = w.build(st);
  tinygltf::TinyGLTF io;
  std::ostringstream out;
  if (!io.WriteGltfSceneToStream(&model, out, false, options.binary))
    throw assets::AssetError("the glTF writer failed");
  if (stats != nullptr) *stats = st;
  const std::string bytes = std::move(out).str();
  return std::vector<unsigned char>(bytes.begin(), bytes.end());
}

}  // namespace lahaut::exporter
