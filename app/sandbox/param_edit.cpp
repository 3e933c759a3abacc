#include "sandbox/param_edit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"

namespace lahaut::sandbox {

namespace {

std::string text(double v) { return scene_keys::format_double(v); }
std::string text(int v) { return std::to_string(v); }
std::string text(long long v) { return std::to_string(v); }
// Shortest text of a float ("0.3", not the double 0.30000001192092896).
std::string text(float v) {
  if (!std::isfinite(v)) return text(static_cast<double>(v));
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : text(static_cast<double>(v));
}

std::string name_of(std::string_view panel, const char* label) {
  return std::string(panel) + " > " + label;
}

// Refuses a non-finite value and clamps the rest into [lo, hi]; the message (or "") goes to
// param_error. Returns false when refused.
template <class T>
bool check_value(SandboxState& s, const std::string& name, T& value, T current, T lo, T hi) {
  if (!std::isfinite(static_cast<double>(value))) {
    s.param_error = name + ": " + text(value) + " refused (not a finite number); kept " + text(current);
    s.status = "value refused: " + name;
    return false;
  }
  const T clamped = std::clamp(value, lo, hi);
  s.param_error = clamped == value ? std::string() :
      name + ": " + text(value) + " is outside [" + text(lo) + ", " + text(hi) + "]; clamped to " + text(clamped);
  value = clamped;
  return true;
}

}  // namespace

double slider_low(const ParamRow& r, const Tunables& d) { return std::min(r.min, r.get(d)); }
double slider_high(const ParamRow& r, const Tunables& d) { return std::max(r.max, r.get(d)); }
float slider_low(const AnimParamRow& r, Tunables& d) { return std::min(r.min, r.ref(d)); }
float slider_high(const AnimParamRow& r, Tunables& d) { return std::max(r.max, r.ref(d)); }

bool set_param(SandboxState& s, const ParamRow& r, double value) {
  const std::string name = name_of(r.panel, r.label.c_str());
  const double current = r.get(s.tunables);
  const double lo = slider_low(r, s.defaults), hi = slider_high(r, s.defaults);
  if (r.widget == Widget::IntSlider && std::isfinite(value)) {
    // Integer text in the messages ("1000000", not "1e+06").
    long long v = std::llround(std::clamp(value, -1e18, 1e18));
    if (!check_value(s, name, v, static_cast<long long>(current), std::llround(lo), std::llround(hi)))
      return false;
    value = static_cast<double>(v);
  } else if (!check_value(s, name, value, current, lo, hi)) {
    return false;
  }
  Tunables next = s.tunables;
  r.set(next, value);
  try {
    validate_scene(next.scene, name);
  } catch (const SceneError& e) {
    s.param_error = std::string(e.what()) + "; kept " + text(current);
    s.status = "value refused: " + name;
    return false;
  }
  s.tunables = std::move(next);
  apply_tunables(s);
  return true;
}

bool set_anim_param(SandboxState& s, const AnimParamRow& r, float value) {
  if (!check_value(s, name_of(r.panel, r.label), value, r.ref(s.tunables), slider_low(r, s.defaults),
                   slider_high(r, s.defaults)))
    return false;
  r.ref(s.tunables) = value;
  apply_tunables(s);
  return true;
}

bool set_bird_count(SandboxState& s, int count) {
  if (!check_value(s, "Flock > birds", count, s.tunables.anim.flock.count, 0, kMaxSliderBirds)) return false;
  s.tunables.anim.flock.count = count;
  apply_tunables(s);
  return true;
}

}  // namespace lahaut::sandbox
