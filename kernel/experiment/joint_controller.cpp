#include "experiment/joint_controller.hpp"

#include <algorithm>
#include <cmath>

namespace skillforge::kernel {
namespace {
constexpr double kRadPerDeg = 3.14159265358979323846 / 180;
}

void JointController::reset(const Perception& now) {
  gains_.fill(PidGains{defaults_.kp, defaults_.ki, defaults_.kd});
  target_deg_ = now.joint_angle_deg;
  previous_target_deg_ = now.joint_angle_deg;
  integral_.fill(0);
  previous_error_.fill(0);
}

JointVelocities JointController::command(const JointTargets& targets, const Perception& now, double cycle_s) {
  JointVelocities out{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (targets.gains[j]) gains_[j] = *targets.gains[j];
    previous_target_deg_[j] = target_deg_[j];
    if (targets.active[j]) target_deg_[j] = targets.angle_deg[j];
    const double error = (target_deg_[j] - now.joint_angle_deg[j]) * kRadPerDeg;
    const double feed_forward = (target_deg_[j] - previous_target_deg_[j]) * kRadPerDeg / cycle_s;
    integral_[j] += error * cycle_s;
    const double derivative = (error - previous_error_[j]) / cycle_s;
    previous_error_[j] = error;
    const PidGains& g = gains_[j];
    const double speed = feed_forward + g.kp * error + g.ki * integral_[j] + g.kd * derivative;
    out[j] = std::clamp(speed, -kJointSpeedLimit_rad_s, kJointSpeedLimit_rad_s);
  }
  return out;
}

}  // namespace skillforge::kernel
