// What an agent exchanges with rcssserver3d on port 3100: perceptor messages in, effector
// messages out (facts: docs/platform.md and docs/simspark.md).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include <skillforge/joints.hpp>
#include <skillforge/world.hpp>

namespace skillforge::simspark {

// One perceptor message, decoded. Perception is in SimSpark's own frames and units (HJ degrees,
// GYR deg/s, ACC m/s², FRP in the foot frame, metres and newtons).
struct Percept {
  double server_time_s = 0;  // (time (now ...))
  double game_time_s = 0;    // (GS (t ...))
  std::string play_mode;     // (GS (pm ...)), e.g. "BeforeKickOff", "PlayOn"
  int uniform_number = 0;    // (GS (unum ...)): only in the one percept that follows the init's cycle
  Perception perception;     // time_s = server_time_s
  std::array<bool, kJointCount> has_joint{};
  bool has_gyro = false, has_accel = false;
};

// Throws ProtocolError: malformed S-expressions, a missing (time (now t)), a number that is not
// one, a joint this NAO does not have, a foot other than lf or rf. Perceptors the agent does not
// use (See, hear, ...) are skipped.
Percept parsePercept(std::string_view message);

std::string sceneMessage(std::string_view rsg = "rsg/agent/nao/nao_hetero.rsg", int robot_type = 0);
std::string initMessage(int uniform_number, std::string_view team);
std::string beamMessage(double x_m, double y_m, double heading_deg);
// Every hinge's target velocity, rad/s, in kJoints order: "(he1 0)(he2 0.5)...(rle6 0)".
std::string effectorMessage(const JointVelocities& velocities_rad_s);
// Ends every agent message in sync mode: the server runs one cycle per (syn).
inline constexpr std::string_view kSyncMessage = "(syn)";

// Numbers as the protocol writes them: shortest form that reads back the same ("0", "-1", "0.5").
std::string protocolNumber(double v);

}  // namespace skillforge::simspark
