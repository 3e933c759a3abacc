#include "sandbox/scene_view.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <string>

namespace lahaut::sandbox {

namespace {

// A label at the top left of a viewport, in ImGui's window coordinates.
void label(const render::Viewport& vp, float ui_scale, int fb_height, const std::string& text, bool diverged) {
  const ImVec2 at{static_cast<float>(vp.x) / ui_scale + 10.0f,
                  static_cast<float>(fb_height - (vp.y + vp.height)) / ui_scale + 8.0f};
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  dl->AddRectFilled({at.x - 4, at.y - 2}, {at.x + size.x + 4, at.y + size.y + 2}, IM_COL32(20, 22, 28, 190), 3.0f);
  dl->AddText(at, diverged ? IM_COL32(255, 110, 100, 255) : IM_COL32(240, 240, 240, 255), text.c_str());
}

std::string name_of(const Simulation& sim) { return sim.backend_name() + (sim.diverged() ? " (DIVERGED)" : ""); }

}  // namespace

float view_aspect(const render::Viewport& vp, CompareMode mode) {
  const float w = static_cast<float>(mode == CompareMode::kSplit ? std::max(1, vp.width / 2) : vp.width);
  return w / static_cast<float>(std::max(1, vp.height));
}

double SceneView::draw(render::SceneRenderer& renderer, const SandboxState& s, const WorldSnapshot& primary,
                       const render::Camera& camera, const render::Viewport& vp, float ui_scale, int fb_height,
                       const render::Viewport* target) {
  const render::Viewport& out = target != nullptr ? *target : vp;
  filter_snapshot(primary, s.view, drawn_[0]);
  filter_anim(s.sim->anim_snapshot(), s.view, drawn_anim_[0]);
  const Simulation* twin = s.compare.twin.sim();
  if (s.compare.mode == CompareMode::kOff || twin == nullptr) {
    renderer.draw(drawn_[0], camera, out, &drawn_anim_[0]);
    return renderer.stats().cpu_ms;
  }
  filter_snapshot(s.compare.twin.snapshot(), s.view, drawn_[1]);
  if (s.compare.mode == CompareMode::kGhost) {
    renderer.draw(drawn_[0], camera, out, &drawn_anim_[0]);
    renderer.draw_ghost(drawn_[1], camera, out);
    label(vp, ui_scale, fb_height, name_of(*s.sim) + ", ghost: " + name_of(*twin), s.sim->diverged() || twin->diverged());
    return renderer.stats().cpu_ms;
  }
  filter_anim(s.compare.twin.anim_snapshot(), s.view, drawn_anim_[1]);
  const SplitSides sides = split_sides(*s.sim, *twin);
  const auto halves_of = [](const render::Viewport& v) {
    const int half = std::max(1, v.width / 2);
    return std::array<render::Viewport, 2>{{{v.x, v.y, half, v.height}, {v.x + half, v.y, v.width - half, v.height}}};
  };
  const auto halves = halves_of(vp), drawn_halves = halves_of(out);
  double ms = 0.0;
  for (int k = 0; k < 2; ++k) {
    const Simulation* sim = k == 0 ? sides.left : sides.right;
    const int i = sim == s.sim.get() ? 0 : 1;
    renderer.draw(drawn_[i], camera, drawn_halves[k], &drawn_anim_[i]);
    ms += renderer.stats().cpu_ms;
    label(halves[k], ui_scale, fb_height, name_of(*sim), sim->diverged());
  }
  return ms;
}

}  // namespace lahaut::sandbox
