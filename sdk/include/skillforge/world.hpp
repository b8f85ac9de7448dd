// What a simulator tells the agent each cycle (perception) and what it tells the experimenter
// (ground truth). Field coordinates: x forward toward the opponent goal, y to the left, z up,
// metres; headings in degrees, counter-clockwise from +x.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "skillforge/joints.hpp"

namespace skillforge {

// One agent cycle, as on SimSpark: an agent perceives and acts every 20 ms.
inline constexpr double kAgentCycle_s = 0.02;

// SimSpark's ball and field.
inline constexpr double kBallRadius_m = 0.042;
inline constexpr double kBallMass_kg = 0.026;
inline constexpr double kFieldHalfLength_m = 15.0;  // the field is 30 x 20 m
inline constexpr double kFieldHalfWidth_m = 10.0;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct FootPressure {
  bool in_contact = false;
  Vec3 point_m;   // centre of pressure, foot frame
  Vec3 force_n;   // total contact force
};

// What an agent perceives in one 20 ms cycle (SimSpark's perceptors).
struct Perception {
  double time_s = 0;
  JointAngles joint_angle_deg{};
  Vec3 gyro_deg_s;       // torso angular velocity
  Vec3 accel_m_s2;       // torso accelerometer
  FootPressure left_foot;
  FootPressure right_foot;
};

// What the experimenter knows that the agent does not.
struct GroundTruth {
  Vec3 torso_position_m;
  double torso_heading_deg = 0;   // yaw of the torso's forward axis
  Vec3 torso_up;                  // the torso's up axis in field coordinates (z < 0.6: fallen)
  Vec3 ball_position_m;
  Vec3 ball_velocity_m_s;
  Vec3 left_foot_m, right_foot_m;  // each foot body's centre of mass
  bool fallen = false;            // torso up z < 0.6 or torso height < 0.25 m
};

// What a replay draws of one body: its shapes, in the body's frame (x forward, y left, z up when
// the robot stands at its zero pose).
struct BodyShape {
  enum class Kind { Box, Sphere };
  Kind kind = Kind::Box;
  Vec3 size_m;     // Box: the full edge lengths; Sphere: the radius in x
  Vec3 centre_m;   // the shape's centre in the body's frame
};

struct BodyModel {
  std::string name;  // the simulator's own, e.g. SimSpark's "lthigh"
  std::vector<BodyShape> shapes;
};

// A body's frame in field coordinates: position, and orientation as a unit quaternion.
struct Pose {
  Vec3 position_m;
  double qw = 1, qx = 0, qy = 0, qz = 0;
};

// Target angular velocity per joint for one cycle, rad/s (SimSpark's hinge effectors).
using JointVelocities = std::array<double, kJointCount>;

}  // namespace skillforge
