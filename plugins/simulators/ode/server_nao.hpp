// SimSpark's NAO (robot type 0) as rcssserver3d 0.7.3 builds it from rsg/agent/nao/*.rsg: every
// body, collider and hinge, in the order and the frame the server creates them. The order
// matters to a twin: ODE keeps bodies, joints and geoms in lists whose order decides the order
// of the solver's rows, so the same model built in another order gives other rounding.
//
// Frame: SimSpark's model frame, +x the robot's right, +y forward, +z up; positions relative to
// the torso centre at spawn, where every body frame is world-aligned.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace skillforge::ode_twin {

enum class Mass { Box, Sphere, Capsule };
enum class Collider { None, Box, Sphere, Capsule };

struct ServerBody {
  std::string_view name;         // the monitor's and SkillForge's body name
  std::array<double, 3> pos_m;   // centre (= centre of mass) relative to the torso centre
  double mass_kg;
  Mass mass_shape;
  std::array<double, 3> size_m;  // Box: edge lengths; Sphere: radius in [0]; Capsule: radius, length
  Collider collider;
  bool foot = false;             // its contacts with the ground are its force perceptor's (FRP)
};

struct ServerHinge {
  std::string_view effector;        // "lle1"
  std::size_t child, parent;        // indices into serverBodies(); attached (child, parent)
  std::array<double, 3> anchor_m;   // relative to the child's centre
  std::array<double, 3> axis;
  double low_deg, high_deg;
  double max_speed_rad_s;           // as the rsg's 6-digit arithmetic made it
};

// In creation order: torso, neck, head, right arm, left arm, right leg, left leg (23).
const std::vector<ServerBody>& serverBodies();
// In creation order: hj1, hj2, raj1-4, laj1-4, rlj1-6, llj1-6 (22).
const std::vector<ServerHinge>& serverHinges();

inline constexpr std::array<double, 3> kSpawnTorso_m = {0, -1, 1.5};  // the scene's torso, world
inline constexpr double kHingeMaxForce = 10;                         // FMax of every hinge motor

}  // namespace skillforge::ode_twin
