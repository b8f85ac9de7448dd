// The reference mode's contact: Simbody's compliant (Hertz / Hunt-Crossley) contact forces,
// integrated with a small step, instead of the fast mode's rigid contact rows.
//
// Shapes: only pairs Simbody supports (docs/platform.md, item 3; unsupported pairs are silently
// ignored). The robot's boxes and head touch the floor as bricks and a sphere; the ball touches
// the floor and the head as a sphere, and the feet and shanks through ellipsoids inscribed in
// their boxes (brick-sphere is not supported). The robot does not touch itself.
#pragma once

#include <Simbody.h>
#include <skillforge/world.hpp>

#include "nao_system.hpp"

namespace skillforge::simbody {

struct CompliantContactParams {
  double ground_friction = 1.0;
  double ball_restitution = 0.8;
};

class CompliantContact {
 public:
  // Adds the contact subsystems and surfaces: before nao.finish().
  CompliantContact(NaoSystem& nao, const CompliantContactParams& params);
  // After nao.finish().
  void finish();
  // The feet's contact forces now (state realized to Dynamics), in each foot's frame.
  void measureFeet(const SimTK::State& state, FootPressure& left, FootPressure& right) const;

 private:
  NaoSystem& nao_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  SimTK::ContactSurfaceIndex foot_surface_[2];
};

}  // namespace skillforge::simbody
