// Which pairs touch, or are about to: the candidate contacts of one step of the velocity-level
// stepper. A contact within its margin but not yet touching is kept as a speculative contact
// (it may approach by at most its gap in one step), so a 20 ms step never tunnels.
#pragma once

#include <vector>

#include <Simbody.h>

#include "nao_system.hpp"

namespace skillforge::simbody {

enum class ContactKind { RobotGround, BallGround, BallRobot };

struct Contact {
  int id = 0;                         // stable across steps, for warm starting
  ContactKind kind = ContactKind::RobotGround;
  SimTK::MobilizedBodyIndex body_a;   // pushed along +normal
  SimTK::MobilizedBodyIndex body_b;   // pushed along -normal; Ground for the floor
  SimTK::Vec3 point_m;                // world, on the surface of b
  SimTK::Vec3 normal;                 // world, unit, from b toward a
  double gap_m = 0;                   // > 0 apart, < 0 penetrating
  int foot = -1;                      // 0 left foot, 1 right foot on the ground, else -1
};

struct ContactMargins {
  double robot_ground_m = 0.02;
  double ball_m = 0.1;  // ball against anything: a kicking foot moves several cm per step
};

inline constexpr int kMaxContactIds = 256;

// Needs Position. Appends to `out` (cleared first).
void detectContacts(const NaoSystem& nao, const SimTK::State& state, const ContactMargins& margins,
                    std::vector<Contact>& out);

}  // namespace skillforge::simbody
