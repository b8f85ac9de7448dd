// What the monitor port (3200) says about the world: the play mode, the game time and, in a full
// state (after "(reqfullstate)"), the ball's and each robot's torso pose — the ground truth of a
// SimSpark experiment. Facts: the captures' monitor_format.md. Incremental (RDS) messages carry
// poses quantised to 5 mm, so their poses are not decoded: ask for a full state every cycle.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <skillforge/world.hpp>

namespace skillforge::simspark {

// A node's local transform: 16 numbers, column-major (OpenGL): local axes in m0-2, m4-6, m8-10,
// the translation in m12-14.
using Slt = std::array<double, 16>;

struct MonitorRobot {
  int uniform_number = 0;
  std::string team;  // "Left" or "Right"
  Slt torso{};       // the AgentAspect, at the torso box centre; local +y is the robot's forward
  // Every rigid body's transform, in the server's order (kNaoBodyOrder for a NAO): [0] is the torso.
  std::vector<Slt> bodies;
};

// The order of a NAO's 23 bodies in the monitor's scene graph (monitor_format.md): the monitor
// sends no names, so this order is their only label.
inline constexpr const char* kNaoBodyOrder[] = {
    "torso",    "neck",      "head",   "rshoulder", "rupperarm", "relbow", "rlowerarm", "lshoulder",
    "lupperarm", "lelbow",   "llowerarm", "rhip1",  "rhip2",     "rthigh", "rshank",    "rankle",
    "rfoot",    "lhip1",     "lhip2",  "lthigh",    "lshank",    "lankle", "lfoot"};
inline constexpr std::size_t kNaoBodyCount = sizeof(kNaoBodyOrder) / sizeof(kNaoBodyOrder[0]);

struct MonitorState {
  bool full = false;  // (RSG 0 1); false for (RDS 0 1)
  double game_time_s = 0;
  std::optional<int> play_mode_index;  // only when it is sent (always in a full state)
  std::vector<std::string> play_modes;  // full states list them; the index refers to this list
  std::optional<Vec3> ball_m;           // full states
  std::vector<MonitorRobot> robots;     // full states
};

// Throws ProtocolError (sexp.hpp) for what is not a monitor message.
MonitorState parseMonitorMessage(std::string_view message);

// A torso transform as SkillForge's ground truth: position, heading (deg, 0 = facing +x) and up.
struct TorsoPose {
  Vec3 position_m;
  double heading_deg = 0;
  Vec3 up;
};
TorsoPose torsoPose(const Slt& torso);

// A body's transform as a pose in SkillForge's body frame (x forward, y left, z up at the zero
// pose; SimSpark's body frames have x right, y forward): position, unit quaternion.
Pose bodyPose(const Slt& body);

}  // namespace skillforge::simspark
