#include "agent_messages.hpp"

#include <cstdio>
#include <cstdlib>

#include "sexp.hpp"

namespace skillforge::simspark {
namespace {

Vec3 vec3(const SExp& list, std::string_view what) {
  return {list.number(1, what), list.number(2, what), list.number(3, what)};
}

// (n name): which joint, foot or sensor an expression is about.
std::string_view nameOf(const SExp& e) {
  const SExp* n = e.find("n");
  if (!n || n->items.size() < 2 || n->items[1].is_list)
    throw ProtocolError("(" + std::string(e.head()) + " ...) has no (n name)");
  return n->items[1].atom;
}

const SExp& member(const SExp& e, std::string_view name) {
  const SExp* m = e.find(name);
  if (!m) throw ProtocolError("(" + std::string(e.head()) + " ...) has no (" + std::string(name) + " ...)");
  return *m;
}

}  // namespace

std::string protocolNumber(double v) {
  if (v == 0) return "0";  // also -0
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

Percept parsePercept(std::string_view message) {
  Percept p;
  bool has_time = false;
  for (const SExp& e : parseMessage(message)) {
    const std::string_view head = e.head();
    if (head == "time") {
      p.server_time_s = member(e, "now").number(1, "the time");
      p.perception.time_s = p.server_time_s;
      has_time = true;
    } else if (head == "GS") {
      if (const SExp* t = e.find("t")) p.game_time_s = t->number(1, "the game time");
      if (const SExp* pm = e.find("pm"); pm && pm->items.size() > 1 && !pm->items[1].is_list) p.play_mode = std::string(pm->items[1].atom);
      if (const SExp* unum = e.find("unum")) p.uniform_number = static_cast<int>(unum->number(1, "the uniform number"));
    } else if (head == "GYR") {
      p.perception.gyro_deg_s = vec3(member(e, "rt"), "a rate");
      p.has_gyro = true;
    } else if (head == "ACC") {
      p.perception.accel_m_s2 = vec3(member(e, "a"), "an acceleration");
      p.has_accel = true;
    } else if (head == "HJ") {
      const std::string_view name = nameOf(e);
      const auto joint = jointIndex(name);
      if (!joint || kJoints[*joint].name != name)
        throw ProtocolError("(HJ (n " + std::string(name) + ") ...): not a joint of this NAO (" + validJointNames() + ")");
      p.perception.joint_angle_deg[*joint] = member(e, "ax").number(1, "the angle");
      p.has_joint[*joint] = true;
    } else if (head == "FRP") {
      const std::string_view foot = nameOf(e);
      if (foot != "lf" && foot != "rf") throw ProtocolError("(FRP (n " + std::string(foot) + ") ...): the feet are lf and rf");
      FootPressure& f = foot == "lf" ? p.perception.left_foot : p.perception.right_foot;
      f.in_contact = true;
      f.point_m = vec3(member(e, "c"), "a point");
      f.force_n = vec3(member(e, "f"), "a force");
    }
  }
  if (!has_time) throw ProtocolError("a percept without (time (now ...))");
  return p;
}

std::string sceneMessage(std::string_view rsg, int robot_type) {
  return "(scene " + std::string(rsg) + " " + std::to_string(robot_type) + ")";
}

std::string initMessage(int uniform_number, std::string_view team) {
  return "(init (unum " + std::to_string(uniform_number) + ")(teamname " + std::string(team) + "))";
}

std::string beamMessage(double x_m, double y_m, double heading_deg) {
  return "(beam " + protocolNumber(x_m) + " " + protocolNumber(y_m) + " " + protocolNumber(heading_deg) + ")";
}

std::string effectorMessage(const JointVelocities& velocities_rad_s) {
  std::string out;
  for (std::size_t j = 0; j < kJointCount; ++j)
    out += "(" + std::string(kJoints[j].effector) + " " + protocolNumber(velocities_rad_s[j]) + ")";
  return out;
}

}  // namespace skillforge::simspark
