#include "simspark_frame.hpp"

#include <cmath>

namespace skillforge::nao {

Pose poseFromSimSparkAxes(const double x_axis[3], const double y_axis[3], const double z_axis[3], const Vec3& position_m) {
  // SkillForge's axes: forward = SimSpark's +y, left = SimSpark's -x, up = +z: R = [y | -x | z].
  const double r00 = y_axis[0], r10 = y_axis[1], r20 = y_axis[2];
  const double r01 = -x_axis[0], r11 = -x_axis[1], r21 = -x_axis[2];
  const double r02 = z_axis[0], r12 = z_axis[1], r22 = z_axis[2];
  Pose pose;
  pose.position_m = position_m;
  // A rotation matrix to a unit quaternion, from its largest diagonal term (stable everywhere).
  const double trace = r00 + r11 + r22;
  double w, x, y, z;
  if (trace > 0) {
    const double s = std::sqrt(trace + 1) * 2;
    w = s / 4, x = (r21 - r12) / s, y = (r02 - r20) / s, z = (r10 - r01) / s;
  } else if (r00 > r11 && r00 > r22) {
    const double s = std::sqrt(1 + r00 - r11 - r22) * 2;
    w = (r21 - r12) / s, x = s / 4, y = (r01 + r10) / s, z = (r02 + r20) / s;
  } else if (r11 > r22) {
    const double s = std::sqrt(1 + r11 - r00 - r22) * 2;
    w = (r02 - r20) / s, x = (r01 + r10) / s, y = s / 4, z = (r12 + r21) / s;
  } else {
    const double s = std::sqrt(1 + r22 - r00 - r11) * 2;
    w = (r10 - r01) / s, x = (r02 + r20) / s, y = (r12 + r21) / s, z = s / 4;
  }
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  pose.qw = w / norm, pose.qx = x / norm, pose.qy = y / norm, pose.qz = z / norm;
  return pose;
}

}  // namespace skillforge::nao
