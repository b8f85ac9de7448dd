// Inverse and forward kinematics of the NAO's legs (SimSpark's model): from where a foot should be
// (ankle position and sole yaw relative to the hip) to the six leg joint angles, and back. The
// hip yaw-pitch joint turns about an axis 45 degrees between up and the side, so a foot yaw
// comes with a hip pitch and roll that the other five joints undo; the IK solves for that.
#pragma once

#include <array>

namespace skillforge::gait {

// SimSpark's NAO: hip joint -> knee 0.12 m, knee -> ankle 0.10 m, ankle -> sole 0.05 m; the hips
// sit 0.055 m to each side of the torso's centre line and 0.115 m below its centre.
inline constexpr double kThigh_m = 0.12;
inline constexpr double kShank_m = 0.10;
inline constexpr double kAnkleHeight_m = 0.05;
inline constexpr double kHipHalfWidth_m = 0.055;

enum class Side { Left, Right };

// Where a foot is, relative to its hip joint, in a frame with the torso's heading but upright
// (x forward, y left, z up): the ankle joint's position and the sole's yaw (deg, counter-clockwise).
// The sole is kept parallel to the ground under a torso pitched forward by `lean_deg`.
struct FootPlacement {
  double x_m = 0, y_m = 0, z_m = -0.2;
  double yaw_deg = 0;
};

// The leg's joints llj1..llj6 (or rlj1..rlj6), degrees, in the simulator's conventions.
using LegAngles = std::array<double, 6>;

// The angles that put the foot there; a target out of reach is pulled in along the hip-ankle
// line, and a yaw the hip yaw-pitch joint cannot make (a toe turned inward) is left out.
LegAngles legInverse(Side side, const FootPlacement& foot, double lean_deg);

// Where these angles put the foot (the inverse of legInverse within the reachable set).
FootPlacement legForward(Side side, const LegAngles& angles, double lean_deg);

}  // namespace skillforge::gait
