// The agent-side joint controller: a skill's target angles become joint speed commands, as an
// agent on SimSpark must send them. The same commands go to every simulator backend.
//
// Per joint: speed = feed-forward + kp * error + ki * integral(error) + kd * d(error)/dt, in
// rad/s with the error in radians (kp in 1/s), clamped to the NAO's 6.1395 rad/s. The
// feed-forward is the target's own speed over the last cycle, so a smooth trajectory is
// followed without lag. Gains a behaviour gives (kp, ki, kd on a <move>) replace the defaults
// for that joint from then on. A joint no skill has moved holds its angle.
#pragma once

#include <array>

#include "skillforge/skill.hpp"

namespace skillforge::kernel {

struct JointControllerDefaults {
  double kp = 20;  // 1/s: a target step is halved in about two cycles
  double ki = 0;
  double kd = 0;
};

class JointController {
 public:
  explicit JointController(JointControllerDefaults defaults = {}) : defaults_(defaults) {}

  // Holds every joint at its angle now and forgets gains set by skills.
  void reset(const Perception& now);
  // The commands for this cycle.
  JointVelocities command(const JointTargets& targets, const Perception& now, double cycle_s);
  // The commands that keep holding the last targets.
  JointVelocities hold(const Perception& now, double cycle_s) { return command(JointTargets{}, now, cycle_s); }

 private:
  JointControllerDefaults defaults_;
  std::array<PidGains, kJointCount> gains_{};
  JointAngles target_deg_{}, previous_target_deg_{}, integral_{}, previous_error_{};
};

}  // namespace skillforge::kernel
