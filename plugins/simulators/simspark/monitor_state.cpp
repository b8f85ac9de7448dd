#include "monitor_state.hpp"

#include <cmath>
#include <cstdlib>

#include "sexp.hpp"

namespace skillforge::simspark {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool isNode(const SExp& e) { return e.head() == "nd"; }

std::optional<Slt> sltOf(const SExp& node) {
  const SExp* slt = node.find("SLT");
  if (!slt) return std::nullopt;
  if (slt->items.size() != 17) throw ProtocolError("(SLT ...) with " + std::to_string(slt->items.size() - 1) + " numbers, not 16");
  Slt m{};
  for (std::size_t i = 0; i < 16; ++i) m[i] = slt->number(i + 1, "a matrix entry");
  return m;
}

// The first mesh in a node's subtree that loads a file whose name contains `model`, or null.
const SExp* meshLoading(const SExp& node, std::string_view model) {
  if (const SExp* load = node.find("load"); load && load->items.size() > 1 && !load->items[1].is_list &&
                                            load->items[1].atom.find(model) != std::string::npos)
    return &node;
  for (const SExp& child : node.items)
    if (isNode(child))
      if (const SExp* found = meshLoading(child, model)) return found;
  return nullptr;
}

// "(resetMaterials matNum1 matLeft matType0 naowhite)": which robot a torso mesh belongs to.
void identify(const SExp& mesh, MonitorRobot& robot) {
  const SExp* materials = mesh.find("resetMaterials");
  if (!materials) return;
  for (const SExp& m : materials->items) {
    if (m.is_list) continue;
    if (m.atom.rfind("matNum", 0) == 0) robot.uniform_number = std::atoi(m.atom.c_str() + 6);
    if (m.atom == "matLeft") robot.team = "Left";
    if (m.atom == "matRight") robot.team = "Right";
  }
}

}  // namespace

MonitorState parseMonitorMessage(std::string_view message) {
  const std::vector<SExp> parts = parseMessage(message);
  if (parts.size() != 3 || !parts[1].is_list || (parts[1].head() != "RSG" && parts[1].head() != "RDS"))
    throw ProtocolError("a monitor message is (environment)(RSG 0 1)|(RDS 0 1)(scene): got " +
                        std::to_string(parts.size()) + " expressions");
  MonitorState state;
  state.full = parts[1].head() == "RSG";
  for (const SExp& p : parts[0].items) {
    const std::string_view name = p.head();
    if (name == "time") state.game_time_s = p.number(1, "the game time");
    else if (name == "play_mode") state.play_mode_index = static_cast<int>(p.number(1, "the play mode"));
    else if (name == "play_modes")
      for (std::size_t i = 1; i < p.items.size(); ++i) state.play_modes.push_back(p.items[i].atom);
  }
  if (!state.full) return state;
  for (const SExp& node : parts[2].items) {
    if (!isNode(node)) continue;
    if (meshLoading(node, "models/soccerball.obj")) {
      if (const auto m = sltOf(node)) state.ball_m = Vec3{(*m)[12], (*m)[13], (*m)[14]};
      continue;
    }
    const SExp* body = meshLoading(node, "models/naobody");
    if (!body) continue;
    // A robot's group: its first child TRF is the torso (the AgentAspect).
    for (const SExp& child : node.items) {
      if (!isNode(child)) continue;
      const auto torso = sltOf(child);
      if (!torso) throw ProtocolError("a robot's first body has no (SLT ...)");
      MonitorRobot robot;
      robot.torso = *torso;
      identify(*body, robot);
      state.robots.push_back(std::move(robot));
      break;
    }
  }
  return state;
}

TorsoPose torsoPose(const Slt& m) {
  TorsoPose pose;
  pose.position_m = {m[12], m[13], m[14]};
  pose.heading_deg = std::atan2(m[5], m[4]) * 180 / kPi;  // local +y, the robot's forward
  pose.up = {m[8], m[9], m[10]};
  return pose;
}

}  // namespace skillforge::simspark
