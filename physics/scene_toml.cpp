// Loading scenes from TOML: `extends` chains (registered names or files), key by key assignment
// through the key table with type checks, and one-line errors naming file, line and key.
#include "scene_toml.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <type_traits>

#include "canopy_builtin_shapes.hpp"
#include "scene_key_set.hpp"
#include "scene_keys.hpp"
#include "scenes/scene_registry.hpp"

namespace lahaut {

namespace fs = std::filesystem;

namespace {

using scene_keys::Key;

// The files being loaded, outermost first (to report `extends` cycles), and for every key the
// file and line that gave the value in force (so validation names the file that set it).
struct LoadContext {
  std::vector<std::string> ids;    // canonical paths; "" for text that is not a file
  std::vector<std::string> names;  // as messages show them
  std::map<std::string, std::string, std::less<>> origin;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw SceneError(where + ": " + what);
}

// User text inside a message, on one line.
std::string one_line(std::string_view s) {
  std::string out;
  for (char c : s) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  return out;
}

std::string q(std::string_view s) {
  std::string out =
      "'";  // appended, not "'" + ...: g++ 12 warns (-Wrestrict) on literal + rvalue string
  out += one_line(s);
  return out += "'";
}

std::string at(const std::string& source, const toml::source_region& r) {
  return r.begin.line > 0 ? source + ":" + std::to_string(r.begin.line) : source;
}

std::string type_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    default:
      return "nothing";
  }
}

// Optimal string alignment distance: a swap of two letters ("cuont") counts as one edit.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The closest candidate when it is close enough to be a typo.
std::optional<std::string> closest(std::string_view word,
                                   const std::vector<std::string>& candidates) {
  const size_t limit = word.size() <= 3 ? 1 : word.size() <= 6 ? 2 : 3;
  std::optional<std::string> best;
  size_t best_d = limit + 1;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string did_you_mean(const std::optional<std::string>& s) {
  return s ? " (did you mean " + q(*s) + "?)" : "";
}

std::optional<std::string> suggest_key(std::string_view table, std::string_view name) {
  std::vector<std::string> same_table;
  for (const auto& k : scene_keys::table())
    if (k.table == table) same_table.emplace_back(k.name);
  if (table.empty())
    for (auto t : scene_keys::table_names()) same_table.emplace_back(t);
  if (auto s = closest(name, same_table)) return table.empty() ? *s : std::string(table) + "." + *s;
  // The right key in the wrong table.
  for (const auto& k : scene_keys::table())
    if (k.name == name) return k.full_name();
  return std::nullopt;
}

// "unknown key 'balloons.cuont' (did you mean 'balloons.count'?)": a file's line and
// set_scene_key say it alike.
std::string unknown_key(std::string_view table, std::string_view name) {
  const std::string full = table.empty() ? std::string(name) : std::string(table) + "." + std::string(name);
  return "unknown key " + q(full) + did_you_mean(suggest_key(table, name));
}

std::string known_scenes() {
  std::string out;
  for (const auto& e : scene_registry()) out += (out.empty() ? "" : ", ") + e.name;
  return "(known: " + out + "; or a .toml file)";
}

std::string unknown_scene(std::string_view name) {
  std::vector<std::string> names;
  for (const auto& e : scene_registry()) names.push_back(e.name);
  const auto s = closest(name, names);
  return "unknown scene " + q(name) + " " + known_scenes() +
         (s ? "; did you mean " + q(*s) + "?" : "");
}

// The whole file, or a SceneError "FILE: cannot open (REASON)".
std::string read_file(const fs::path& file, const std::string& prefix = {}) {
  const auto cannot = [&](int err) {
    throw SceneError(prefix + file.string() + ": cannot open (" + std::strerror(err) + ")");
  };
  std::error_code ec;
  if (fs::is_directory(file, ec)) cannot(EISDIR);
  errno = 0;
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) cannot(errno ? errno : ENOENT);
  std::string text;
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool bad = std::ferror(f);
  const int err = errno;
  std::fclose(f);
  if (bad) cannot(err ? err : EIO);
  return text;
}

std::string canonical_id(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return (ec ? fs::absolute(p, ec) : c).lexically_normal().string();
}

// A list of the (key, value) pairs of a table in the order the file gives them (toml++ keeps
// tables sorted by name), so that the first error reported is the first in the file.
std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(const toml::table& t) {
  std::vector<std::pair<const toml::key*, const toml::node*>> out;
  for (auto&& [k, v] : t) out.emplace_back(&k, &v);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    const auto &ra = a.first->source().begin, &rb = b.first->source().begin;
    return ra.line != rb.line ? ra.line < rb.line : ra.column < rb.column;
  });
  return out;
}

class Assigner {
 public:
  explicit Assigner(const std::string& source) : source_(source) {}

  void assign(const Key& key, const toml::node& node, SceneSpec& spec) const {
    const std::string name = key.full_name();
    key.visit(spec, [&](auto& member) { set(member, node, key, name); });
  }

 private:
  std::string where(const toml::node& n) const { return at(source_, n.source()); }
  [[noreturn]] void wrong(const toml::node& n, const std::string& name,
                          const std::string& want) const {
    fail(where(n), q(name) + " must be " + want + ", got " + type_text(n));
  }

  double number(const toml::node& n, const std::string& name) const {
    if (auto v = n.as_floating_point()) return v->get();
    if (auto v = n.as_integer()) return static_cast<double>(v->get());
    wrong(n, name, "a number");
  }

  Vec3 vec3(const toml::node& n, const std::string& name) const {
    const toml::array* a = n.as_array();
    if (!a) wrong(n, name, "an array of 3 numbers");
    if (a->size() != 3)
      fail(where(n), q(name) + " must be an array of 3 numbers, got " + std::to_string(a->size()) +
                         (a->size() == 1 ? " element" : " elements"));
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(*a->get(i), name + "[" + std::to_string(i) + "]");
    return v;
  }

  Vec3 colour(const toml::node& n, const std::string& name) const {
    if (auto s = n.as_string()) {
      const std::string& t = s->get();
      const auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
      if (t.size() != 7 || t[0] != '#' || !std::all_of(t.begin() + 1, t.end(), hex))
        fail(where(n), q(name) + " must be \"#rrggbb\" (6 hex digits) or [r, g, b], got \"" +
                           one_line(t) + "\"");
      Vec3 c;
      for (int i = 0; i < 3; ++i) c[i] = std::stoi(t.substr(1 + 2 * i, 2), nullptr, 16) / 255.0;
      return c;
    }
    if (!n.is_array()) wrong(n, name, "[r, g, b] or \"#rrggbb\"");
    return vec3(n, name);
  }

  void set(double& out, const toml::node& n, const Key&, const std::string& name) const {
    out = number(n, name);
  }

  // "count = 1e9" is a float in TOML: say how to write it as an integer.
  [[noreturn]] void not_integer(const toml::node& n, const std::string& name) const {
    const auto f = n.as_floating_point();
    if (f && std::isfinite(f->get()) && std::floor(f->get()) == f->get() && std::abs(f->get()) < 1e18)
      fail(where(n), q(name) + " must be an integer, got float " + scene_keys::format_double(f->get()) +
                         " (write " + std::to_string(static_cast<long long>(f->get())) + ")");
    wrong(n, name, "an integer");
  }

  void set(int& out, const toml::node& n, const Key&, const std::string& name) const {
    auto v = n.as_integer();
    if (!v) not_integer(n, name);
    const int64_t x = v->get();
    if (x < INT_MIN || x > INT_MAX)
      fail(where(n), q(name) + " = " + std::to_string(x) + " is out of range (at most " +
                         std::to_string(INT_MAX) + ")");
    out = static_cast<int>(x);
  }

  void set(uint64_t& out, const toml::node& n, const Key&, const std::string& name) const {
    if (auto v = n.as_integer()) {
      if (v->get() < 0) fail(where(n), q(name) + " must be >= 0, got " + std::to_string(v->get()));
      out = static_cast<uint64_t>(v->get());
      return;
    }
    // TOML integers stop at 2^63 - 1; larger seeds come as decimal strings.
    if (auto s = n.as_string()) {
      const std::string& t = s->get();
      uint64_t x = 0;
      auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
      if (t.empty() || ec != std::errc() || end != t.data() + t.size())
        fail(where(n),
             q(name) + " must be an integer (or a decimal string), got \"" + one_line(t) + "\"");
      out = x;
      return;
    }
    not_integer(n, name);
  }

  void set(bool& out, const toml::node& n, const Key&, const std::string& name) const {
    auto v = n.as_boolean();
    if (!v) wrong(n, name, "true or false");
    out = v->get();
  }

  void set(std::string& out, const toml::node& n, const Key&, const std::string& name) const {
    auto v = n.as_string();
    if (!v) wrong(n, name, "a string");
    out = v->get();
  }

  void set(Vec3& out, const toml::node& n, const Key&, const std::string& name) const {
    out = vec3(n, name);
  }

  // The animation layer's single-precision parameters: read as doubles (and range-checked as
  // such by validate), then narrowed; the writer writes the float's shortest text back.
  void set(float& out, const toml::node& n, const Key&, const std::string& name) const {
    out = static_cast<float>(number(n, name));
  }

  void set(glm::vec3& out, const toml::node& n, const Key& key, const std::string& name) const {
    out = glm::vec3(key.palette ? colour(n, name) : vec3(n, name));
  }

  void set(std::vector<Vec3>& out, const toml::node& n, const Key& key,
           const std::string& name) const {
    const toml::array* a = n.as_array();
    if (!a) wrong(n, name, key.palette ? "an array of colours" : "an array of [x, y, z]");
    std::vector<Vec3> v;
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string item = name + "[" + std::to_string(i) + "]";
      v.push_back(key.palette ? colour(*a->get(i), item) : vec3(*a->get(i), item));
    }
    out = std::move(v);
  }

  // curtains.sizes: [[w, h], ...]; the ranges and the count are validate's.
  void set(std::vector<Vec2>& out, const toml::node& n, const Key&, const std::string& name) const {
    const toml::array* a = n.as_array();
    if (!a) wrong(n, name, "an array of [w, h]");
    std::vector<Vec2> v;
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string item = name + "[" + std::to_string(i) + "]";
      const toml::node& e = *a->get(i);
      const toml::array* pair = e.as_array();
      if (!pair) wrong(e, item, "[w, h], an array of 2 numbers");
      if (pair->size() != 2)
        fail(where(e), q(item) + " must be [w, h], an array of 2 numbers, got " +
                           std::to_string(pair->size()) + (pair->size() == 1 ? " element" : " elements"));
      v.emplace_back(number(*pair->get(0), item + "[0]"), number(*pair->get(1), item + "[1]"));
    }
    out = std::move(v);
  }

  const std::string& source_;
};

SceneSpec load_text(std::string_view text, const std::string& source, const fs::path& base_dir,
                    const std::string& id, LoadContext& ctx);

// A [meshes] path, relative to the directory of the file that names it.
void resolve_mesh_path(const Key& key, SceneSpec& spec, const fs::path& base_dir) {
  key.visit(spec, [&](auto& member) {
    if constexpr (std::is_same_v<std::decay_t<decltype(member)>, std::string>) {
      const fs::path p{member};
      if (!member.empty() && p.is_relative() && !base_dir.empty()) member = (base_dir / p).lexically_normal().string();
    }
  });
}

// canopy.shape, relative to the directory of the file that names it when it is there; else as
// written, for the app's loader to find among the shipped meshes (assets/meshes/canopy/), so a
// registered scene and its file name a shipped shape alike. A built-in shape's name (no file
// extension: canopy_builtin_shapes.hpp) stays a name.
void resolve_canopy_path(SceneSpec& spec, const fs::path& base_dir) {
  std::string& member = spec.canopy.shape;
  const fs::path p{member};
  std::error_code ec;
  if (canopy_shapes::is_builtin(member)) return;  // a built-in shape's name, never a file
  if (!member.empty() && p.is_relative() && !base_dir.empty() && fs::is_regular_file(base_dir / p, ec))
    member = (base_dir / p).lexically_normal().string();
}

SceneSpec load_base(const std::string& target, const std::string& where, const fs::path& base_dir,
                    LoadContext& ctx) {
  const SceneEntry* entry = find_scene(target);
  const fs::path path = base_dir / target;
  std::error_code ec;
  const bool is_file = target.ends_with(".toml") || (!entry && fs::is_regular_file(path, ec));
  if (!is_file) {
    if (!entry) fail(where, "'extends' names an " + unknown_scene(target));
    return entry->build();
  }
  const std::string display = path.lexically_normal().string();
  const std::string id = canonical_id(path);
  const auto seen = std::find(ctx.ids.begin(), ctx.ids.end(), id);
  if (seen != ctx.ids.end()) {
    std::string chain;
    for (const auto& n : ctx.names) chain += n + " -> ";
    fail(where, "extends cycle " + chain + ctx.names[seen - ctx.ids.begin()]);
  }
  const std::string text = read_file(path, where + ": 'extends' = \"" + one_line(target) + "\": ");
  return load_text(text, display, path.parent_path(), id, ctx);
}

SceneSpec load_text(std::string_view text, const std::string& source, const fs::path& base_dir,
                    const std::string& id, LoadContext& ctx) {
  toml::table doc;
  try {
    doc = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw SceneError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": syntax error: " + one_line(e.description()));
  }
  ctx.ids.push_back(id);
  ctx.names.push_back(source);

  SceneSpec spec;
  if (const toml::node* ext = doc.get("extends")) {
    auto target = ext->as_string();
    if (!target)
      fail(at(source, ext->source()),
           "'extends' must be a string (a scene name or a .toml file), got " + type_text(*ext));
    spec = load_base(target->get(), at(source, ext->source()), base_dir, ctx);
  }

  const Assigner assigner(source);
  const auto& tables = scene_keys::table_names();
  for (const auto& [k, node] : in_file_order(doc)) {
    const std::string_view name = k->str();
    if (name == "extends") continue;
    const std::string where = at(source, k->source());
    if (const Key* key = scene_keys::find("", name)) {
      assigner.assign(*key, *node, spec);
      ctx.origin[key->full_name()] = at(source, node->source());
      continue;
    }
    if (std::find(tables.begin(), tables.end(), name) == tables.end()) {
      if (node->is_table()) {
        std::vector<std::string> names(tables.begin(), tables.end());
        const auto s = closest(name, names);
        fail(where, "unknown table '[" + one_line(name) + "]'" +
                        (s ? " (did you mean '[" + *s + "]'?)" : ""));
      }
      fail(where, unknown_key("", name));
    }
    const toml::table* t = node->as_table();
    if (!t) fail(where, q(name) + " must be a table, got " + type_text(*node));
    for (const auto& [sub, value] : in_file_order(*t)) {
      const Key* key = scene_keys::find(name, sub->str());
      if (!key)
        fail(at(source, sub->source()), unknown_key(name, sub->str()));
      assigner.assign(*key, *value, spec);
      ctx.origin[key->full_name()] = at(source, value->source());
      if (name == "meshes") resolve_mesh_path(*key, spec, base_dir);
      if (name == "canopy" && sub->str() == "shape") resolve_canopy_path(spec, base_dir);
    }
  }
  ctx.ids.pop_back();
  ctx.names.pop_back();
  return spec;
}

void validate_loaded(const SceneSpec& spec, const std::string& source, const LoadContext& ctx) {
  scene_keys::validate(spec, [&](std::string_view key) {
    auto it = ctx.origin.find(key);
    return it != ctx.origin.end() ? it->second : source;
  });
}

}  // namespace

SceneSpec load_scene_file(const fs::path& file) {
  const std::string text = read_file(file);
  LoadContext ctx;
  const std::string source = file.string();
  SceneSpec spec = load_text(text, source, file.parent_path(), canonical_id(file), ctx);
  validate_loaded(spec, source, ctx);
  return spec;
}

SceneSpec load_scene_string(std::string_view toml_text, const std::string& source,
                            const fs::path& base_dir) {
  LoadContext ctx;
  SceneSpec spec = load_text(toml_text, source, base_dir, "", ctx);
  validate_loaded(spec, source, ctx);
  return spec;
}

const Key& find_scene_key(std::string_view full_key, const std::string& where) {
  const size_t dot = full_key.find('.');
  const std::string_view table = dot == std::string_view::npos ? std::string_view() : full_key.substr(0, dot);
  const std::string_view name = dot == std::string_view::npos ? full_key : full_key.substr(dot + 1);
  const Key* key = scene_keys::find(table, name);
  if (!key) fail(where, unknown_key(table, name));
  return *key;
}

void set_scene_key(SceneSpec& spec, std::string_view full_key, const toml::node& value,
                   const std::string& where) {
  const Key& key = find_scene_key(full_key, where);
  SceneSpec next = spec;
  Assigner(where).assign(key, value, next);
  validate_scene(next, where);
  spec = std::move(next);
}

SceneSpec resolve_scene(std::string_view name_or_path) {
  if (const SceneEntry* e = find_scene(name_or_path)) {
    SceneSpec spec = e->build();
    validate_scene(spec, "scene " + e->name);
    return spec;
  }
  const fs::path path{std::string(name_or_path)};
  std::error_code ec;
  if (name_or_path.ends_with(".toml") || fs::exists(path, ec)) return load_scene_file(path);
  throw SceneError(unknown_scene(name_or_path));
}

}  // namespace lahaut
