// The fidelity cases one by one (balloon_cases.cpp, hanging_cases.cpp); fidelity.cpp tables them.
#pragma once

#include <string_view>

#include "fidelity/fidelity.hpp"

namespace lahaut::fidelity {

Result pendulum_period(std::string_view backend);
Result pendulum_decay(std::string_view backend);
Result pendulum_energy(std::string_view backend);
Result terminal_speed(std::string_view backend);
Result altitude_step(std::string_view backend);
Result altitude_step_tethers(std::string_view backend);
Result string_sag(std::string_view backend);
Result curtain_stretch(std::string_view backend);

}  // namespace lahaut::fidelity
