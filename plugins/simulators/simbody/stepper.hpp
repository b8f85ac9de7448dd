// A way of advancing the NAO's world by one 20 ms agent cycle under SimSpark-like joint
// velocity commands. Two exist: the velocity-level stepper (fast, one step per cycle like
// SimSpark's ODE) and Simbody's compliant contact with a small fixed step (the reference).
#pragma once

#include <skillforge/world.hpp>

#include "nao_system.hpp"

namespace skillforge::simbody {

struct CycleReadings {
  FootPressure left_foot, right_foot;  // robot-frame vectors, foot frame
  SimTK::Vec3 torso_acceleration_m_s2;  // world frame, over the last cycle
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual const NaoSystem& nao() const = 0;
  // The current state; it may be changed between cycles (beam, ball), then call changed().
  virtual SimTK::State& state() = 0;
  virtual void changed() {}
  // One agent cycle: joint speed targets (rad/s), already clamped to the joint speed limit.
  virtual void cycle(const JointVelocities& command, double cycle_s) = 0;
  virtual const CycleReadings& readings() const = 0;
};

}  // namespace skillforge::simbody
