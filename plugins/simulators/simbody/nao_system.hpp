// The Simbody multibody system of one NAO and a ball: the model is built once per simulator
// instance; experiments start from a copy of its default state.
//
// Simbody traps (docs/platform.md): every file including Simbody must be compiled
// without -DNDEBUG and as C++17; this plugin's CMakeLists.txt sees to both.
#pragma once

#include <array>
#include <vector>

#include <Simbody.h>
#include <skillforge/world.hpp>

#include "nao_model.hpp"

namespace skillforge::simbody {
using namespace skillforge::nao;  // the NAO as data, shared with the other simulators
}

namespace skillforge::simbody {

inline constexpr double kGravity_m_s2 = 9.81;

class NaoSystem {
 public:
  // Builds the bodies and gravity. A stepper may add forces or contact surfaces, then calls
  // finish() once.
  NaoSystem();
  NaoSystem(const NaoSystem&) = delete;
  NaoSystem& operator=(const NaoSystem&) = delete;

  // Realizes the topology; the default state has the zero pose, standing on the ground at the
  // origin facing +x, and the ball at rest 1 m ahead.
  void finish();

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;

  std::vector<SimTK::MobilizedBody> bodies;  // parallel to naoBodies(); [0] is the torso
  SimTK::MobilizedBody ball;

  const SimTK::State& defaultState() const { return default_state_; }

  // Indices of each joint's angle and speed in the state (after finish()).
  std::array<SimTK::QIndex, kJointCount> joint_q{};
  std::array<SimTK::UIndex, kJointCount> joint_u{};
  std::array<SimTK::MobilizedBodyIndex, kJointCount> joint_body{};

  // Moves the robot to (x, y) facing heading_deg, upright, keeping its joint angles, with its
  // lowest point clearance_m above the ground, at rest. Needs a state realized to Position.
  void beam(SimTK::State& state, double x_m, double y_m, double heading_deg, double clearance_m) const;
  void placeBall(SimTK::State& state, const Vec3& position_m, const Vec3& velocity_m_s) const;

  JointAngles jointAngles_deg(const SimTK::State& state) const;
  // Needs Velocity.
  GroundTruth groundTruth(const SimTK::State& state) const;
  // For replays: the bodies' shapes (a shapeless link as a small sphere), then their poses.
  std::vector<BodyModel> bodyModels() const;
  std::vector<Pose> bodyPoses(const SimTK::State& state) const;
  // Lowest point of the robot's shapes above the ground (Position).
  double lowestPoint_m(const SimTK::State& state) const;

 private:
  SimTK::State default_state_;
  std::size_t left_foot_ = 0, right_foot_ = 0;  // indices into bodies
};

inline SimTK::Vec3 toSimTK(const V3& v) { return {v.x, v.y, v.z}; }
inline Vec3 fromSimTK(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

// The corners of a box of full size `size`, centred on the origin.
std::array<SimTK::Vec3, 8> boxCorners(const V3& size);

}  // namespace skillforge::simbody
