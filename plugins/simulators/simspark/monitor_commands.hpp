// What a trainer sends on the monitor port (3200): placing the ball and the agent at any time,
// whatever the play mode, setting the play mode, and asking for a full state.
#pragma once

#include <string>
#include <string_view>

#include <skillforge/world.hpp>

namespace skillforge::simspark {

std::string ballCommand(const Vec3& position_m, const Vec3& velocity_m_s);
// The agent's torso to (x, y, z), facing heading_deg (0: +x).
std::string moveAgentCommand(int uniform_number, std::string_view side, double x_m, double y_m, double z_m,
                             double heading_deg);
std::string playModeCommand(std::string_view mode);
inline constexpr std::string_view kRequestFullState = "(reqfullstate)";

}  // namespace skillforge::simspark
