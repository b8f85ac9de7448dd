// SimSpark's NAO (robot type 0) as plain data: bodies, masses, joint anchors and axes, and the
// shapes that touch the ground and the ball, shared by the simulator plugins (the simspark one
// draws the robot with it). Taken from SimSpark's rsg files and checked against
// the body poses the official server reports (../shared/simspark-captures).
//
// Frame: the robot standing at the zero pose with every joint at 0, torso centre at the origin,
// x forward, y to the left, z up (SimSpark's own rsg frame is x right, y forward: a vector
// (a, b, c) there is (b, -a, c) here). At the zero pose every body frame is parallel to this one.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include <skillforge/joints.hpp>
#include <skillforge/world.hpp>

namespace skillforge::nao {

struct V3 {
  double x = 0, y = 0, z = 0;
};

enum class Shape { None, Box, Sphere };

struct NaoBody {
  std::string_view name;          // SimSpark's body name
  int parent = -1;                // index into bodies(), -1 = the world (free root)
  std::optional<std::size_t> joint;  // index into kJoints of the hinge to the parent
  double mass_kg;
  V3 centre_m;                    // centre of mass at the zero pose
  V3 anchor_m;                    // the hinge's anchor at the zero pose
  V3 axis;                        // the hinge's axis (unit), positive angles by the right-hand rule
  Shape shape;                    // what collides, centred on the body's centre
  V3 box_size_m;                  // full edge lengths, for Shape::Box
  double sphere_radius_m = 0;     // for Shape::Sphere; also the inertia of a shapeless body
};

// Index 0 is the torso, the root; a body comes after its parent.
const std::vector<NaoBody>& naoBodies();

// The index in naoBodies() of the body a joint moves.
std::size_t bodyOfJoint(std::size_t joint);
// The index in naoBodies() of SimSpark's body `name` ("lfoot"); throws std::logic_error if none.
std::size_t bodyNamed(std::string_view name);
// What a replay draws of each body: its shape (a shapeless link as a small sphere of its
// inertia radius), in the order of naoBodies().
std::vector<BodyModel> naoBodyModels();

double naoTotalMass_kg();

// SimSpark's hinge motors' torque limit (the ball, the field and the joint speed limit are the
// SDK's: skillforge/world.hpp, skillforge/joints.hpp).
inline constexpr double kMotorTorqueLimit_Nm = 10.0;

}  // namespace skillforge::nao
