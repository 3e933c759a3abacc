// load_mesh and load_mesh_from_memory: assimp import, node transforms baked in, triangles grouped
// by material so a house of many objects costs one draw call per material. Both entry points
// share every check after the bytes are found (known assimp failures refused first, then the
// scene's shape), so fuzzing the memory one (fuzz/mesh_load_fuzz.cpp) fuzzes what users hit.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <glm/common.hpp>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>
#include <utility>

#include "asset_io/asset_error.hpp"
#include "asset_io/asset_paths.hpp"
#include "asset_io/image.hpp"
#include "asset_io/mesh_data.hpp"

namespace lahaut::assets {

namespace fs = std::filesystem;

void MeshData::compute_bounds() {
  if (vertices.empty()) {
    bounds_min = bounds_max = glm::vec3(0.0f);
    return;
  }
  bounds_min = bounds_max = vertices.front().position;
  for (const Vertex& v : vertices) {
    bounds_min = glm::min(bounds_min, v.position);
    bounds_max = glm::max(bounds_max, v.position);
  }
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A texture named by a material: next to the mesh, else in assets/textures by file name.
fs::path resolve_texture(const fs::path& mesh_file, const std::string& name) {
  if (name.empty()) return {};
  fs::path p(name);
  // Regular files only: a name such as /dev/stdin or a folder is no texture (and would block or fail).
  std::error_code ec;
  if (p.is_absolute() && fs::is_regular_file(p, ec)) return p;
  const fs::path near = mesh_file.parent_path() / p;
  if (fs::is_regular_file(near, ec)) return near;
  const fs::path shared = asset_dir() / "textures" / p.filename();
  if (fs::is_regular_file(shared, ec)) return shared;
  warn("texture " + name + " named by " + mesh_file.string() + " not found; using the material colour");
  return {};
}

// A texture that is there must decode: refused now, naming the mesh that names it, rather than
// later when it is uploaded (a 512x512 PNG decodes in a few milliseconds).
void check_texture(const fs::path& mesh_file, const fs::path& texture) {
  try {
    (void)load_image(texture);
  } catch (const AssetError& e) {
    throw AssetError(std::string(e.what()) + "; named by " + mesh_file.string());
  }
}

Material read_material(const aiMaterial* m, const fs::path& file) {
  Material out;
  aiString name;
  if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
  aiColor3D c;
  if (m->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) out.color = {c.r, c.g, c.b};
  if (m->Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS) out.specular = std::max({c.r, c.g, c.b});
  float f = 0.0f;
  if (m->Get(AI_MATKEY_SHININESS, f) == AI_SUCCESS && f > 0.0f) out.shininess = f;
  if (m->Get(AI_MATKEY_OPACITY, f) == AI_SUCCESS) out.opacity = std::clamp(f, 0.0f, 1.0f);
  aiString tex;
  if (m->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS) out.texture = resolve_texture(file, tex.C_Str());
  if (!out.texture.empty()) check_texture(file, out.texture);
  out.glass = lower(out.name).find("glass") != std::string::npos || out.opacity < 0.99f;
  if (out.glass && out.opacity >= 0.99f) out.opacity = 0.25f;
  return out;
}

struct Group {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
};

// The bounds of what a node (or mesh) holds; empty until a vertex is added.
struct Extent {
  glm::vec3 lo{0.0f}, hi{0.0f};
  bool any = false;
  void add(const glm::vec3& p) {
    lo = any ? glm::min(lo, p) : p;
    hi = any ? glm::max(hi, p) : p;
    any = true;
  }
  void add(const Extent& e) {
    if (e.any) add(e.lo), add(e.hi);
  }
};

void name_part(std::vector<NamedPart>& named, const aiString& name, const Extent& e) {
  if (e.any && name.length > 0) named.push_back({name.C_Str(), e.lo, e.hi});
}

Extent collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, std::map<unsigned, Group>& groups,
               const std::vector<bool>& glass_meshes, size_t& ignored, std::vector<NamedPart>& named) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  Extent here;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
      ignored += mesh->mNumFaces;
      continue;
    }
    // An object called "glass" is glass whatever its material: keep it in a group of its own.
    const unsigned key = mesh->mMaterialIndex + (glass_meshes[node->mMeshes[i]] ? 1000000u : 0u);
    Group& g = groups[key];
    const auto base = static_cast<uint32_t>(g.vertices.size());
    Extent of_mesh;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      Vertex out;
      const aiVector3D p = transform * mesh->mVertices[v];
      out.position = {p.x, p.y, p.z};
      of_mesh.add(out.position);
      if (mesh->HasNormals()) {
        aiVector3D n = normal_matrix * mesh->mNormals[v];
        n.Normalize();
        out.normal = {n.x, n.y, n.z};
      }
      if (mesh->HasTextureCoords(0)) out.uv = {mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y};
      g.vertices.push_back(out);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) {
        ++ignored;
        continue;
      }
      for (int k = 0; k < 3; ++k) g.indices.push_back(base + face.mIndices[k]);
    }
    if (mesh->mName != node->mName) name_part(named, mesh->mName, of_mesh);
    here.add(of_mesh);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    here.add(collect(scene, node->mChildren[c], transform, groups, glass_meshes, ignored, named));
  if (node != scene->mRootNode) name_part(named, node->mName, here);
  return here;
}

// assimp 5.2's PLY reader loops forever on a header that never ends (found by fuzz/mesh_load_fuzz):
// a PLY whose first 64 KiB hold no line "end_header" is refused before assimp sees it.
constexpr size_t kPlyHeaderScan = 64 * 1024;

bool ply_head_without_end_header(std::string_view head) {
  head = head.substr(0, kPlyHeaderScan);
  const std::string_view line = "\nend_header";
  for (size_t at = head.find(line); at != std::string_view::npos; at = head.find(line, at + 1)) {
    const size_t end = at + line.size();
    if (end == head.size() || head[end] == '\n' || head[end] == '\r') return false;
  }
  return true;
}

bool ply_without_end_header(const fs::path& file) {
  if (lower(file.extension().string()) != ".ply") return false;
  std::ifstream in(file, std::ios::binary);
  std::string head(kPlyHeaderScan, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return ply_head_without_end_header(head);
}

// assimp 5.2's OFF reader trusts the file: a face line whose corner count is 0 or above 9 makes it
// read freed memory (a SEGV, found by fuzz/mesh_off_fuzz), a line of 4096 characters or more
// overruns its line buffer, and header counts beyond the lines given drive its allocations. So an
// OFF text is read the way assimp reads it (lines are runs between line ends, the text stops at a
// NUL) and refused unless the header is [ST][C][N][4]OFF with three counts, the vertex lines are
// all there, and each face line lists 1 to 9 corners that name vertices. Empty when sound.
std::string off_problem(std::string_view text) {
  text = text.substr(0, text.find('\0'));
  const auto line_end = [](char c) { return c == '\n' || c == '\r' || c == '\f'; };
  const auto space = [&](char c) { return c == ' ' || c == '\t' || line_end(c); };
  size_t at = 0;
  const auto token = [&]() {
    while (at < text.size() && space(text[at])) ++at;
    const size_t from = at;
    while (at < text.size() && !space(text[at])) ++at;
    return text.substr(from, at - from);
  };
  const auto count = [](std::string_view t, uint64_t& n) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string_view::npos) return false;
    n = std::stoull(std::string(t));
    return true;
  };
  std::string_view head = token();
  for (const std::string_view prefix : {"ST", "C", "N", "4"})
    if (head.substr(0, prefix.size()) == prefix && head.size() > 3) head.remove_prefix(prefix.size());
  if (head != "OFF") return "no OFF header (OFF, COFF, NOFF, STOFF or 4OFF)";
  uint64_t vertices = 0, faces = 0, edges = 0;
  if (!count(token(), vertices) || !count(token(), faces) || !count(token(), edges))
    return "the OFF header needs three counts: vertices, faces, edges";
  while (at < text.size() && space(text[at])) ++at;  // as assimp's NextToken, so the lines align
  if (at < text.size() && text[at] == '#') return "a comment right after the OFF header";
  std::vector<std::string_view> lines;
  while (at < text.size() && lines.size() < vertices + faces) {
    while (at < text.size() && line_end(text[at])) ++at;
    const size_t from = at;
    while (at < text.size() && !line_end(text[at])) ++at;
    if (at > from) lines.push_back(text.substr(from, at - from));
  }
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].size() >= 4096) return "line " + std::to_string(i + 2) + " is 4096 characters or longer";
  if (lines.size() < vertices + faces)
    return "the header counts " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces, the file has " + std::to_string(lines.size()) + " lines after it";
  for (uint64_t f = 0; f < faces; ++f) {
    const std::string_view line = lines[vertices + f];
    size_t pos = 0;
    const auto next = [&]() {
      while (pos < line.size() && space(line[pos])) ++pos;
      const size_t from = pos;
      while (pos < line.size() && !space(line[pos])) ++pos;
      return line.substr(from, pos - from);
    };
    uint64_t corners = 0;
    if (!count(next(), corners) || corners == 0 || corners > 9)
      return "face " + std::to_string(f) + " does not start with its corner count (1 to 9)";
    for (uint64_t k = 0; k < corners; ++k) {
      uint64_t index = 0;
      if (!count(next(), index) || index >= vertices)
        return "face " + std::to_string(f) + " names no vertex of the " + std::to_string(vertices) + " (corner " +
               std::to_string(k) + ")";
    }
  }
  return "";
}

// assimp 5.2's COLLADA reader sizes each <float_array> (and int, Name, bool, IDREF arrays) by its
// count attribute and reads the values into it: a count below the values given, or none, makes it
// write out of bounds or through a null pointer (a SEGV, found by fuzz/mesh_dae_fuzz). So each
// such array must say a count equal to the number of values it holds. Empty when sound.
std::string dae_problem(std::string_view text) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  for (size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    size_t name_end = at + 1;
    while (name_end < text.size() && !space(text[name_end]) && text[name_end] != '>' && text[name_end] != '/') ++name_end;
    const std::string_view name = text.substr(at + 1, name_end - at - 1);
    if (name.size() <= 6 || name.substr(name.size() - 6) != "_array") continue;
    std::string label = "<";  // built by appending: GCC 12 warns (-Wrestrict, falsely) on "<" + string
    label.append(name).append(">");
    const size_t close = text.find('>', name_end);
    if (close == std::string_view::npos) return label + " is not closed";
    const std::string_view tag = text.substr(name_end, close - name_end);
    const size_t attr = tag.find("count=");
    if (attr == std::string_view::npos || attr + 7 > tag.size()) return label + " without a count";
    const char quote = tag[attr + 6];
    const size_t value_end = tag.find(quote, attr + 7);
    const std::string_view value =
        value_end == std::string_view::npos ? std::string_view() : tag.substr(attr + 7, value_end - attr - 7);
    if ((quote != '"' && quote != '\'') || value.empty() || value.size() > 9 ||
        value.find_first_not_of("0123456789") != std::string_view::npos)
      return label + " count is not a whole number";
    const uint64_t count = std::stoull(std::string(value));
    uint64_t values = 0;
    if (tag.empty() || tag.back() != '/') {
      const size_t content_end = std::min(text.find('<', close), text.size());
      const std::string_view content = text.substr(close + 1, content_end - close - 1);
      for (size_t i = 0; i < content.size();) {
        while (i < content.size() && space(content[i])) ++i;
        if (i < content.size()) ++values;
        while (i < content.size() && !space(content[i])) ++i;
      }
    }
    if (values != count)
      return label + " holds " + std::to_string(values) + " values, its count says " + std::to_string(count);
  }
  return "";
}

// assimp 5.2's GLB reader trusts the chunk lengths in the binary header: a JSON chunk said to be
// gigabytes long had it allocate and read for minutes (a timeout, found by fuzz/mesh_gltf_fuzz).
// So the header's total length and each chunk's must fit in the bytes there are. `head` is the
// file's start (at least its first two chunk headers when there), `size` its whole length.
std::string glb_problem(std::string_view head, uint64_t size) {
  const auto u32 = [&](size_t at) {
    uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(head[at + k]);
    return v;
  };
  if (head.size() < 20 || head.substr(0, 4) != "glTF") return "not a GLB file (no glTF header)";
  if (u32(8) > size) return "the GLB header says " + std::to_string(u32(8)) + " bytes, the file has " + std::to_string(size);
  const uint64_t json = u32(12);
  if (20 + json > size) return "the GLB JSON chunk runs past the end of the file";
  const uint64_t bin_at = 20 + ((json + 3) / 4) * 4;
  if (bin_at + 8 <= size && bin_at + 8 <= head.size() && bin_at + 8 + u32(bin_at) > size)
    return "the GLB binary chunk runs past the end of the file";
  return "";
}

// assimp 5.2's FBX converter follows the Connections section's links from each object to its
// parents recursively: an object linked to itself, or any cycle of links, recurses until the stack
// overflows (found by fuzz/mesh_fbx_fuzz: `C: "OO",200,200`). So, in an ASCII FBX, the links
// (C: "OO"/"OP"/"PO"/"PP", child, parent) must not form a cycle. Binary FBX files are not checked
// (their links are binary records). Empty when sound.
std::string fbx_problem(std::string_view text) {
  if (text.substr(0, 18) == "Kaydara FBX Binary") return "";
  std::map<std::string, std::vector<std::string>> parents;
  for (size_t at = text.find("C:"); at != std::string_view::npos; at = text.find("C:", at + 2)) {
    size_t i = at + 2;
    const auto skip = [&] {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == ',')) ++i;
    };
    const auto id = [&] {
      skip();
      // As a number (assimp reads 0200 as 200): the sign, then the digits without leading zeros.
      std::string out;
      if (i < text.size() && text[i] == '-') out += text[i++];
      const size_t from = i;
      while (i < text.size() && text[i] == '0') ++i;
      const size_t significant = i;
      while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
      if (i == from) return std::string();  // no digits: not a link
      out += i > significant ? text.substr(significant, i - significant) : std::string_view("0");
      return out;
    };
    skip();
    if (i >= text.size() || text[i] != '"') continue;
    const size_t type_end = text.find('"', i + 1);
    if (type_end == std::string_view::npos) continue;  // "OO", "OP", ... (assimp takes any)
    i = type_end + 1;
    const std::string child = id(), parent = id();
    if (child.empty() || parent.empty()) continue;
    if (child == parent) return "object " + child + " is linked to itself in Connections";
    parents[child].push_back(parent);
  }
  // A cycle: depth-first from every object, colouring those on the current path.
  std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
  for (const auto& start : parents) {
    if (state[start.first] != 0) continue;
    std::vector<std::pair<std::string, size_t>> path{{start.first, 0}};
    state[start.first] = 1;
    while (!path.empty()) {
      auto& [node, next] = path.back();
      const auto it = parents.find(node);
      if (it == parents.end() || next >= it->second.size()) {
        state[node] = 2;
        path.pop_back();
        continue;
      }
      const std::string up = it->second[next++];
      if (state[up] == 1) return "the Connections links of object " + up + " form a cycle";
      if (state[up] == 0) {
        state[up] = 1;
        path.emplace_back(up, 0);
      }
    }
  }
  return "";
}

std::string text_problem(std::string_view format, std::string_view text) {
  if (format == "off") return off_problem(text);
  if (format == "dae") return dae_problem(text);
  if (format == "glb") return glb_problem(text, text.size());
  if (format == "fbx") return fbx_problem(text);
  return "";
}

// The checks above for a file, by its extension (assimp picks its reader the same way).
std::string file_problem(const fs::path& file) {
  const std::string format = lower(file.extension().string());
  if (format != ".off" && format != ".dae" && format != ".glb" && format != ".fbx") return "";
  std::ifstream in(file, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return text_problem(format.substr(1), text);
}

// What assimp 5.2 can hand back from a malformed file that its post-processing (or the GPU) would
// read out of bounds: a face with no vertices (a malformed PLY; assimp's triangulation aborts on
// it) or a face naming a vertex its mesh does not have (a PLY face list with an index past the
// vertex count; found by fuzz/mesh_ply_fuzz). Empty when the faces are sound.
std::string bad_face(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0) return "a face with no vertices";
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          return "face " + std::to_string(f) + " names vertex " + std::to_string(face.mIndices[k]) + " of " +
                 std::to_string(mesh.mNumVertices);
    }
  }
  return "";
}

// The IO system load_mesh_from_memory gives assimp: one file, named "memory_input.FORMAT", holding
// the bytes, and no other. Not assimp's own ReadFileFromMemory: its MemoryIOSystem answers "yes"
// for every name that starts with its magic file name, so an OBJ's mtllib, missing, fell back to
// "$$$___magic___$$$.mtl" and the OBJ's own bytes were read again as a material library
// (assimp's MTL parser then crashed on them; found by fuzz/mesh_obj_fuzz). Here an mtllib or a
// glTF buffer uri names a file that does not exist, as the docs of load_mesh_from_memory say.
class OneMemoryFile : public Assimp::IOSystem {
 public:
  OneMemoryFile(std::string name, std::string_view bytes) : name_(std::move(name)), bytes_(bytes) {}
  bool Exists(const char* file) const override { return file != nullptr && name_ == file; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char*) override {
    if (!Exists(file)) return nullptr;
    return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes_.data()), bytes_.size(), false);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  std::string name_;
  std::string_view bytes_;  // the caller's, alive for the import
};

constexpr unsigned kPostProcess = aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_SortByPType;

// The scene assimp read (without post-processing) into triangles grouped by material. `file`
// names the mesh in messages and anchors its textures.
MeshData to_mesh_data(Assimp::Importer& importer, const aiScene* scene, const fs::path& file,
                      const MeshLoadOptions& options) {
  const std::string what = "cannot load mesh " + file.string() + ": ";
  unsigned flags = kPostProcess;
  if (options.join_vertices) flags |= aiProcess_JoinIdenticalVertices;
  // Read, then post-process: assimp 5.2 aborts (ai_assert in its triangulation) on a face with no
  // vertices, which a malformed PLY yields (found by fuzz/mesh_load_fuzz), and reads past a mesh's
  // vertices for an index out of range, so those are refused first.
  if (scene != nullptr)
    if (const std::string why = bad_face(*scene); !why.empty()) throw AssetError(what + why);
  if (scene != nullptr) scene = importer.ApplyPostProcessing(flags);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mRootNode == nullptr) {
    std::string reason = importer.GetErrorString();
    if (const auto nl = reason.find('\n'); nl != std::string::npos) reason.resize(nl);
    throw AssetError(what + (reason.empty() ? "unreadable" : reason));
  }
  std::vector<bool> glass_meshes(scene->mNumMeshes, false);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i)
    glass_meshes[i] = lower(scene->mMeshes[i]->mName.C_Str()).find("glass") != std::string::npos;
  std::map<unsigned, Group> groups;
  size_t ignored = 0;  // points and lines: a face of fewer than 3 corners, as a cut file ends
  MeshData out;
  collect(scene, scene->mRootNode, aiMatrix4x4(), groups, glass_meshes, ignored, out.named);

  out.source = file.string();
  for (auto& [key, g] : groups) {
    if (g.indices.empty()) continue;
    MeshPart part;
    const unsigned material_index = key % 1000000u;
    if (material_index < scene->mNumMaterials) part.material = read_material(scene->mMaterials[material_index], file);
    if (key >= 1000000u && !part.material.glass) {
      part.material.glass = true;
      part.material.opacity = std::min(part.material.opacity, 0.25f);
    }
    part.first_index = static_cast<uint32_t>(out.indices.size());
    part.index_count = static_cast<uint32_t>(g.indices.size());
    const auto base = static_cast<uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), g.vertices.begin(), g.vertices.end());
    for (uint32_t i : g.indices) out.indices.push_back(base + i);
    out.parts.push_back(std::move(part));
  }
  if (scene->mNumMeshes == 0) throw AssetError(what + "no mesh in the file (is it a mesh?)");
  if (out.indices.empty()) throw AssetError(what + "no triangles in the file, only points or lines");
  if (ignored > 0)
    warn("mesh " + file.string() + ": " + std::to_string(ignored) +
         " points or lines ignored, only triangles are drawn (a face cut short: a truncated file?)");
  for (size_t i = 0; i < out.vertices.size(); ++i) {
    const glm::vec3& p = out.vertices[i].position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw AssetError(what + "vertex " + std::to_string(i) + " is not finite (nan or inf)");
  }
  out.compute_bounds();
  return out;
}

}  // namespace

MeshData load_mesh(const fs::path& file, const MeshLoadOptions& options) {
  const std::string what = "cannot load mesh " + file.string() + ": ";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw AssetError(what + "file not found");
  if (ply_without_end_header(file)) throw AssetError(what + "PLY header without end_header (truncated?)");
  if (const std::string why = file_problem(file); !why.empty()) throw AssetError(what + why);
  Assimp::Importer importer;
  return to_mesh_data(importer, importer.ReadFile(file.string(), 0), file, options);
}

MeshData load_mesh_from_memory(std::string_view bytes, std::string_view format, const fs::path& name,
                               const MeshLoadOptions& options) {
  const std::string what = "cannot load mesh " + name.string() + ": ";
  if (bytes.empty()) throw AssetError(what + "empty file");
  const std::string hint = lower(std::string(format));
  if (hint.empty() || hint.size() > 16 || hint.find_first_of("./\\") != std::string::npos)
    throw AssetError(what + "no format given (a file extension such as obj or ply)");
  if (hint == "ply" && ply_head_without_end_header(bytes))
    throw AssetError(what + "PLY header without end_header (truncated?)");
  if (const std::string why = text_problem(hint, bytes); !why.empty()) throw AssetError(what + why);
  const std::string file = "memory_input." + hint;  // assimp picks its reader by this extension
  Assimp::Importer importer;
  importer.SetIOHandler(new OneMemoryFile(file, bytes));  // owned by the importer
  return to_mesh_data(importer, importer.ReadFile(file, 0), name, options);
}

}  // namespace lahaut::assets
