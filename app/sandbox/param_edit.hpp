// A slider's new value on its way to the simulation. ImGui's ctrl+click lets the user type any
// text into a slider ("nan", "inf", "1e308", "-5"), so every change goes through here: a value
// that is not finite is refused (the slider keeps its value), one outside the slider's range is
// clamped to it, and the scene with the new value must still pass validate_scene. What was
// refused or clamped goes to SandboxState::param_error, which the panels show in red; the
// running scene never sees a refused value. GL-free.
#pragma once

#include "sandbox/param_table.hpp"
#include "sandbox/sandbox_state.hpp"

namespace lahaut::sandbox {

// The slider's range: the row's, widened to hold the scene's own value.
double slider_low(const ParamRow& row, const Tunables& defaults);
double slider_high(const ParamRow& row, const Tunables& defaults);

// Sets the row's value (clamped) and hands the tunables to the simulation; returns false, with
// the reason in state.param_error, when the value was refused and nothing changed.
bool set_param(SandboxState& state, const ParamRow& row, double value);

}  // namespace lahaut::sandbox
