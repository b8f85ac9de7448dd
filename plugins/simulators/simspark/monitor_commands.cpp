#include "monitor_commands.hpp"

#include "agent_messages.hpp"

namespace skillforge::simspark {

std::string ballCommand(const Vec3& p, const Vec3& v) {
  return "(ball (pos " + protocolNumber(p.x) + " " + protocolNumber(p.y) + " " + protocolNumber(p.z) + ") (vel " +
         protocolNumber(v.x) + " " + protocolNumber(v.y) + " " + protocolNumber(v.z) + "))";
}

std::string moveAgentCommand(int uniform_number, std::string_view side, double x_m, double y_m, double z_m,
                             double heading_deg) {
  return "(agent (unum " + std::to_string(uniform_number) + ") (team " + std::string(side) + ") (move " +
         protocolNumber(x_m) + " " + protocolNumber(y_m) + " " + protocolNumber(z_m) + " " +
         protocolNumber(heading_deg) + "))";
}

std::string playModeCommand(std::string_view mode) { return "(playMode " + std::string(mode) + ")"; }

}  // namespace skillforge::simspark
