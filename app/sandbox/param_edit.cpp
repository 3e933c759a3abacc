#include "sandbox/param_edit.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "physics/scene_keys.hpp"
#include "physics/scene_toml.hpp"

namespace lahaut::sandbox {

namespace {

std::string text(double v) { return scene_keys::format_double(v); }
std::string text(long long v) { return std::to_string(v); }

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

}  // namespace lahaut::sandbox
