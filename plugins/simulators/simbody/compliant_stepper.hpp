// The reference mode: Simbody's compliant (Hertz / Hunt-Crossley) contact with a small fixed
// step, to check that a result is not an artefact of the fast mode.
//
// Shapes: only pairs Simbody supports (PLATFORM-NOTES item 3). The robot's boxes and head touch
// the floor as bricks and a sphere; the ball touches the floor and the head as a sphere and the
// feet and shanks through ellipsoids inscribed in their boxes (brick-sphere is not supported).
// The motors are explicit torques, SimSpark's velocity servos approximated by tracking the
// integral of the commanded speed, limited to the motor torque; gains scale with each joint's
// inertia so the explicit integrator stays stable.
#pragma once

#include <memory>

#include "stepper.hpp"

namespace skillforge::simbody {

struct CompliantStepperParams {
  double step_s = 0.0005;
  double motor_torque_limit_Nm = kMotorTorqueLimit_Nm;
  double ground_friction = 1.0;
  double ball_restitution = 0.8;
  double ball_linear_drag = 0.01;
  double ball_angular_drag = 0.00005;
};

class CompliantStepper final : public Stepper {
 public:
  explicit CompliantStepper(const CompliantStepperParams& params);
  ~CompliantStepper() override;
  const NaoSystem& nao() const override { return nao_; }
  SimTK::State& state() override { return state_; }
  void changed() override;
  void cycle(const JointVelocities& command, double cycle_s) override;
  const CycleReadings& readings() const override { return readings_; }

  class Servos;  // the motors and the ball's drag, as a Simbody custom force

 private:
  void measureFeet();

  CompliantStepperParams params_;
  NaoSystem nao_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  Servos* servos_ = nullptr;  // owned by the system
  SimTK::State state_;
  std::unique_ptr<SimTK::SemiExplicitEulerIntegrator> integrator_;
  SimTK::ContactSurfaceIndex foot_surface_[2];
  CycleReadings readings_;
};

}  // namespace skillforge::simbody
