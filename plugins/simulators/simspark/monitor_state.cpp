#include "monitor_state.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "sexp.hpp"
#include "simspark_frame.hpp"

namespace skillforge::simspark {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0'; }

// A full state is 10 KB every cycle, mostly scene nodes nobody needs (lights, field, goals,
// flags). So the scene is scanned as text, its lists found by their parentheses, and only the
// numbers wanted are read; the environment, small, is parsed as S-expressions (sexp.hpp).

// The end of the list that opens at text[begin] (one past its ')').
std::size_t listEnd(std::string_view text, std::size_t begin) {
  int depth = 0;
  for (std::size_t at = begin; at < text.size(); ++at) {
    const char c = text[at];
    if (c == '(') ++depth;
    else if (c == ')' && --depth == 0) return at + 1;
  }
  throw ProtocolError("malformed S-expression: '(' at byte " + std::to_string(begin) + " is never closed");
}

// The lists in `text`, in order; atoms between them are skipped (a node's "nd TRF").
std::vector<std::string_view> listsIn(std::string_view text) {
  std::vector<std::string_view> lists;
  for (std::size_t at = 0; at < text.size();) {
    if (text[at] != '(') {
      if (text[at] == ')') throw ProtocolError("malformed S-expression: unexpected ')' at byte " + std::to_string(at));
      ++at;
      continue;
    }
    const std::size_t end = listEnd(text, at);
    lists.push_back(text.substr(at, end - at));
    at = end;
  }
  return lists;
}

// What is inside a list's parentheses.
std::string_view inside(std::string_view list) { return list.substr(1, list.size() - 2); }

// The first (SLT m0 ... m15) in `text`: a node's own transform comes before its children's.
std::optional<Slt> firstSlt(std::string_view text) {
  const std::size_t at = text.find("(SLT");
  if (at == std::string_view::npos) return std::nullopt;
  const std::string_view slt = inside(text.substr(at, listEnd(text, at) - at)).substr(3);
  Slt m{};
  std::size_t n = 0, i = 0;
  while (i < slt.size()) {
    if (isBlank(slt[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < slt.size() && !isBlank(slt[j])) ++j;
    double v = 0;
    const auto [end, error] = std::from_chars(slt.data() + i, slt.data() + j, v);
    if (error != std::errc() || end != slt.data() + j || !std::isfinite(v))
      throw ProtocolError("(SLT ...): '" + std::string(slt.substr(i, j - i)) + "' is not a number");
    if (n == 16) throw ProtocolError("(SLT ...) with more than 16 numbers");
    m[n++] = v;
    i = j;
  }
  if (n != 16) throw ProtocolError("(SLT ...) with " + std::to_string(n) + " numbers, not 16");
  return m;
}

bool isNode(std::string_view list) { return list.size() > 3 && list.compare(0, 3, "(nd") == 0 && (list[3] == ')' || isBlank(list[3]) || list[3] == '('); }

// "(resetMaterials matNum1 matLeft matType0 naowhite)" on a robot's body mesh: which robot it is.
void identify(std::string_view group, MonitorRobot& robot) {
  const std::size_t mesh = group.find("models/naobody");
  const std::size_t at = group.find("(resetMaterials", mesh);
  if (at == std::string_view::npos) return;
  const std::string_view materials = inside(group.substr(at, listEnd(group, at) - at));
  for (std::size_t i = 0; i < materials.size();) {
    if (isBlank(materials[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < materials.size() && !isBlank(materials[j])) ++j;
    const std::string_view m = materials.substr(i, j - i);
    if (m.rfind("matNum", 0) == 0) robot.uniform_number = std::atoi(std::string(m.substr(6)).c_str());
    if (m == "matLeft") robot.team = "Left";
    if (m == "matRight") robot.team = "Right";
    i = j;
  }
}

}  // namespace

// The message's three lists: the environment, the header and the scene, which is the rest of the
// message (not scanned for its end here: that is most of the message).
std::vector<std::string_view> topLevel(std::string_view message) {
  std::vector<std::string_view> top;
  std::size_t at = 0;
  for (int k = 0; k < 2 && at < message.size(); ++k) {
    while (at < message.size() && isBlank(message[at])) ++at;
    if (at >= message.size() || message[at] != '(') break;
    const std::size_t end = listEnd(message, at);
    top.push_back(message.substr(at, end - at));
    at = end;
  }
  while (at < message.size() && isBlank(message[at])) ++at;
  std::size_t last = message.size();
  while (last > at && isBlank(message[last - 1])) --last;
  if (at < last) {
    if (message[at] != '(' || message[last - 1] != ')')
      throw ProtocolError("malformed S-expression at byte " + std::to_string(at) + ": text outside parentheses");
    top.push_back(message.substr(at, last - at));
  }
  return top;
}

MonitorState parseMonitorMessage(std::string_view message) {
  std::vector<std::string_view> top = topLevel(message);
  if (top.size() != 3 || (top[1].substr(0, 4) != "(RSG" && top[1].substr(0, 4) != "(RDS"))
    throw ProtocolError("a monitor message is (environment)(RSG 0 1)|(RDS 0 1)(scene): got " +
                        std::to_string(top.size()) + " expressions");
  MonitorState state;
  state.full = top[1].substr(0, 4) == "(RSG";
  const std::vector<SExp> environment = parseMessage(top[0]);
  for (const SExp& p : environment.front().items) {
    const std::string_view name = p.head();
    if (name == "time") state.game_time_s = p.number(1, "the game time");
    else if (name == "play_mode") state.play_mode_index = static_cast<int>(p.number(1, "the play mode"));
    else if (name == "play_modes")
      for (std::size_t i = 1; i < p.items.size(); ++i) state.play_modes.emplace_back(p.items[i].atom);
  }
  if (!state.full) return state;
  for (const std::string_view node : listsIn(inside(top[2]))) {
    if (!isNode(node)) continue;
    if (node.find("models/soccerball.obj") != std::string_view::npos) {
      if (const auto m = firstSlt(node)) state.ball_m = Vec3{(*m)[12], (*m)[13], (*m)[14]};
      continue;
    }
    if (node.find("models/naobody") == std::string_view::npos) continue;
    // A robot's group: its child nodes are its bodies, the first one the torso (the AgentAspect).
    MonitorRobot robot;
    for (const std::string_view child : listsIn(inside(node))) {
      if (!isNode(child)) continue;
      const auto transform = firstSlt(child);
      if (!transform) throw ProtocolError("a robot's body " + std::to_string(robot.bodies.size()) + " has no (SLT ...)");
      robot.bodies.push_back(*transform);
    }
    if (robot.bodies.empty()) throw ProtocolError("a robot's group has no bodies");
    robot.torso = robot.bodies.front();
    identify(node, robot);
    state.robots.push_back(std::move(robot));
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

Pose bodyPose(const Slt& m) {
  const double x[3] = {m[0], m[1], m[2]}, y[3] = {m[4], m[5], m[6]}, z[3] = {m[8], m[9], m[10]};
  return nao::poseFromSimSparkAxes(x, y, z, {m[12], m[13], m[14]});
}

}  // namespace skillforge::simspark
