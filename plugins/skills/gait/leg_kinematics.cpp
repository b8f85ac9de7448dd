#include "leg_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace skillforge::gait {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHipYawPitchMin_deg = -90, kHipYawPitchMax_deg = 1;  // both legs' llj1/rlj1 range
double rad(double deg) { return deg * kPi / 180; }
double deg(double rad) { return rad * 180 / kPi; }

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// The joint axes in the torso frame, with the simulator's signs: a positive pitch swings a leg
// forward (about -y), a positive roll tilts it to the left (about +x).
const Vector3d kPitchAxis{0, -1, 0};
const Vector3d kRollAxis{1, 0, 0};
Vector3d hipYawPitchAxis(Side side) {
  const double c = std::sqrt(0.5);
  return {0, c, side == Side::Left ? -c : c};  // rsg (-1, 0, -+1)/sqrt 2 (naoleg.rsg's lj1_axis)
}

Matrix3d rotation(const Vector3d& axis, double angle_rad) { return AngleAxisd(angle_rad, axis).toRotationMatrix(); }
Matrix3d leanRotation(double lean_deg) { return rotation(Vector3d::UnitY(), rad(lean_deg)); }

struct BelowHipYawPitch {
  LegAngles angles{};
  double residual_yaw_rad = 0;  // the sole's yaw the last five joints cannot make
};

// Given the hip yaw-pitch angle, the other five joints from the foot's position and orientation
// in the torso frame.
BelowHipYawPitch solveBelow(Side side, double hip_yaw_pitch_deg, const Vector3d& ankle, const Matrix3d& sole) {
  BelowHipYawPitch out;
  out.angles[0] = hip_yaw_pitch_deg;
  const Matrix3d r1 = rotation(hipYawPitchAxis(side), rad(hip_yaw_pitch_deg));
  const Vector3d p1 = r1.transpose() * ankle;
  const Matrix3d f1 = r1.transpose() * sole;

  const double roll = std::atan2(p1.y(), -p1.z());
  const Matrix3d r2 = rotation(kRollAxis, roll);
  const Vector3d p2 = r2.transpose() * p1;
  const Matrix3d f2 = r2.transpose() * f1;

  const double reach = std::clamp(std::hypot(p2.x(), p2.z()), 0.03, kThigh_m + kShank_m - 1e-6);
  const double knee_inner = std::acos(std::clamp(
      (kThigh_m * kThigh_m + kShank_m * kShank_m - reach * reach) / (2 * kThigh_m * kShank_m), -1.0, 1.0));
  const double hip_to_line = std::acos(std::clamp(
      (kThigh_m * kThigh_m + reach * reach - kShank_m * kShank_m) / (2 * kThigh_m * reach), -1.0, 1.0));
  const double hip_pitch = std::atan2(p2.x(), -p2.z()) + hip_to_line;
  const double knee = -(kPi - knee_inner);

  // What is left for the ankle: the sole's orientation below the shank, pitch then roll.
  const Matrix3d m = rotation(kPitchAxis, hip_pitch + knee).transpose() * f2;
  const double ankle_pitch = std::atan2(m(2, 0), m(0, 0));  // a rotation about -y by this
  const double ankle_roll = std::atan2(m(2, 1), m(2, 2));
  out.residual_yaw_rad = std::atan2(m(1, 0), m(0, 0));
  out.angles[1] = deg(roll);
  out.angles[2] = deg(hip_pitch);
  out.angles[3] = deg(knee);
  out.angles[4] = deg(ankle_pitch);
  out.angles[5] = deg(ankle_roll);
  return out;
}

}  // namespace

LegAngles legInverse(Side side, const FootPlacement& foot, double lean_deg) {
  const Matrix3d lean = leanRotation(lean_deg);
  const Vector3d ankle = lean.transpose() * Vector3d(foot.x_m, foot.y_m, foot.z_m);
  const Matrix3d sole = lean.transpose() * rotation(Vector3d::UnitZ(), rad(foot.yaw_deg));

  // The hip yaw-pitch joint (-90..1 deg) turns the toe outward only: the left foot
  // counter-clockwise, the right one clockwise. Bisect for the angle that leaves no yaw to the other five
  // joints (the residual is monotonic in it); a yaw it cannot make takes the nearest end.
  auto residual = [&](double angle) { return solveBelow(side, angle, ankle, sole).residual_yaw_rad; };
  double lo = kHipYawPitchMin_deg, hi = kHipYawPitchMax_deg;
  const double at_lo = residual(lo), at_hi = residual(hi);
  if ((at_lo > 0) == (at_hi > 0)) return solveBelow(side, std::abs(at_lo) < std::abs(at_hi) ? lo : hi, ankle, sole).angles;
  for (int i = 0; i < 40; ++i) {
    const double mid = (lo + hi) / 2;
    if ((residual(mid) > 0) == (at_lo > 0)) lo = mid; else hi = mid;
  }
  return solveBelow(side, (lo + hi) / 2, ankle, sole).angles;
}

FootPlacement legForward(Side side, const LegAngles& a, double lean_deg) {
  const Matrix3d r1 = rotation(hipYawPitchAxis(side), rad(a[0]));
  const Matrix3d r2 = r1 * rotation(kRollAxis, rad(a[1]));
  const Matrix3d thigh = r2 * rotation(kPitchAxis, rad(a[2]));
  const Matrix3d shank = thigh * rotation(kPitchAxis, rad(a[3]));
  const Matrix3d sole = shank * rotation(kPitchAxis, rad(a[4])) * rotation(kRollAxis, rad(a[5]));
  const Vector3d ankle = thigh * Vector3d(0, 0, -kThigh_m) + shank * Vector3d(0, 0, -kShank_m);
  const Matrix3d lean = leanRotation(lean_deg);
  const Vector3d p = lean * ankle;
  const Matrix3d s = lean * sole;
  return {p.x(), p.y(), p.z(), deg(std::atan2(s(1, 0), s(0, 0)))};
}

}  // namespace skillforge::gait
