// scene_to_toml: a SceneSpec as a complete TOML scene file, every key of the table given, with
// numbers written so that they read back to the very same doubles.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

#include "scene_keys.hpp"
#include "scene_toml.hpp"

namespace lahaut {

namespace {

// TOML tells floats from integers by a '.' or an exponent; nan and inf are floats already.
std::string as_toml_float(std::string t) {
  if (t.find_first_of(".eEni") == std::string::npos) t += ".0";
  return t;
}
std::string float_text(double v) { return as_toml_float(scene_keys::format_double(v)); }
std::string float_text(float v) { return as_toml_float(scene_keys::format_float(v)); }

// Vec3 (double) and glm::vec3 (the [flock] and [exhaust] keys, float) alike.
template <class V>
std::string vec_text(const V& v) {
  std::string out = "[";
  out += float_text(v.x);
  out += ", ";
  out += float_text(v.y);
  out += ", ";
  out += float_text(v.z);
  return out += "]";
}

std::string string_text(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

}  // namespace

std::string scene_keys::value_text(const scene_keys::Key& key, const SceneSpec& spec) {
  return key.visit(spec, [](const auto& v) -> std::string {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
      return float_text(v);
    } else if constexpr (std::is_same_v<T, int>) {
      return std::to_string(v);
    } else if constexpr (std::is_same_v<T, uint64_t>) {
      // TOML integers are signed 64-bit; larger seeds are written as a decimal string.
      if (v > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
        return string_text(std::to_string(v));
      return std::to_string(v);
    } else if constexpr (std::is_same_v<T, bool>) {
      return v ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      return string_text(v);
    } else if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, glm::vec3>) {
      return vec_text(v);
    } else if constexpr (std::is_same_v<T, std::vector<Vec2>>) {
      std::string out = "[";
      for (size_t i = 0; i < v.size(); ++i) {
        out += i ? ", [" : "[";
        out += float_text(v[i].x);
        out += ", ";
        out += float_text(v[i].y);
        out += "]";
      }
      return out + "]";
    } else {
      std::string out = "[";
      for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + vec_text(v[i]);
      return out + "]";
    }
  });
}

std::string scene_to_toml(const SceneSpec& spec) {
  std::ostringstream out;
  out << "# Lahaut scene, every key given (written by scene_to_toml; the format: "
         "docs/scenes.md).\n";
  // Tables in the order they first appear, each written once with all its keys: a block of rows
  // added at the table's end for one feature (house.hull, ...) lands in its own table.
  std::vector<std::string_view> tables;
  for (const auto& key : scene_keys::table())
    if (std::find(tables.begin(), tables.end(), key.table) == tables.end()) tables.push_back(key.table);
  for (const std::string_view table : tables) {
    if (!table.empty()) out << "\n[" << table << "]\n";
    for (const auto& key : scene_keys::table())
      if (key.table == table) out << key.name << " = " << scene_keys::value_text(key, spec) << "\n";
  }
  return out.str();
}

}  // namespace lahaut
