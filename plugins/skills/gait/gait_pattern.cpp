#include "gait_pattern.hpp"

#include <algorithm>
#include <cmath>

namespace skillforge::gait {
namespace {

constexpr double kPi = 3.14159265358979323846;

double lerp(double a, double b, double s) { return a + (b - a) * s; }
double smooth(double s) { return (1 - std::cos(kPi * s)) / 2; }

// A foot's pose on the ground plane: position and yaw.
struct Planar {
  double x = 0, y = 0, yaw_deg = 0;
};

Planar compose(const Planar& a, const Planar& b) {
  const double c = std::cos(a.yaw_deg * kPi / 180), s = std::sin(a.yaw_deg * kPi / 180);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.yaw_deg + b.yaw_deg};
}

Planar inverse(const Planar& a) {
  const double c = std::cos(a.yaw_deg * kPi / 180), s = std::sin(a.yaw_deg * kPi / 180);
  return {-(c * a.x + s * a.y), -(-s * a.x + c * a.y), -a.yaw_deg};
}

// A placement (relative to its hip) as a pose in the body frame, and back.
Planar planarInBody(const FootPlacement& f, bool left) {
  return {f.x_m, f.y_m + (left ? kHipHalfWidth_m : -kHipHalfWidth_m), f.yaw_deg};
}
FootPlacement placementOf(const Planar& p, bool left, double z_m) {
  return {p.x, p.y - (left ? kHipHalfWidth_m : -kHipHalfWidth_m), z_m, p.yaw_deg};
}

}  // namespace

GaitPattern::GaitPattern(const GaitParameters& p, const FeetPlacement& start) : parameters_(p) {
  if (p.step_y_m != 0) left_leads_ = p.step_y_m > 0;
  else if (p.turn_deg != 0) left_leads_ = p.turn_deg > 0;
  else left_leads_ = true;
  FeetPlacement from = start;
  for (int i = 0; i < 2 * p.cycles; ++i) {
    const bool left_swings = (i % 2 == 0) == left_leads_;
    const FeetPlacement to = target(i % 2, left_swings);
    steps_.push_back({left_swings, from, to});
    from = to;
  }
}

FeetPlacement GaitPattern::target(int step_in_cycle, bool left_swings) const {
  const GaitParameters& p = parameters_;
  const bool opening = step_in_cycle == 0;
  FootPlacement swing, stance;
  swing.x_m = p.step_x_m;
  stance.x_m = -p.step_x_m;
  swing.y_m = opening ? p.step_y_m / 2 : 0;
  stance.y_m = opening ? -p.step_y_m / 2 : 0;
  swing.yaw_deg = opening ? p.turn_deg / 2 : 0;
  stance.yaw_deg = opening ? -p.turn_deg / 2 : 0;
  swing.z_m = stance.z_m = -p.hip_height_m;
  FeetPlacement out = left_swings ? FeetPlacement{swing, stance} : FeetPlacement{stance, swing};
  out.left.y_m += p.foot_spread_m;
  out.right.y_m -= p.foot_spread_m;
  return out;
}

FeetPlacement GaitPattern::at(double t_s) const {
  const GaitParameters& p = parameters_;
  const double step_time = p.step_time_s;
  const int index = std::clamp(static_cast<int>(std::floor(t_s / step_time)), 0, static_cast<int>(steps_.size()) - 1);
  const Step& step = steps_[index];
  const double phase = std::clamp(t_s / step_time - index, 0.0, 1.0);
  const double ds = std::clamp(p.double_support, 0.0, 0.9);
  const double swing_phase = std::clamp((phase - ds / 2) / (1 - ds), 0.0, 1.0);

  // The feet as planar poses in the body frame (about the torso's centre line, not each hip).
  // The standing foot stays where it is on the ground while the body moves steadily from where
  // it was to where the step's targets put it: a rigid motion, turning included. The swinging
  // foot stays on the ground too while both feet are down, and in between goes along an arc to
  // its landing place. So the feet never slide, on the ground or against each other.
  const bool left = step.left_swings;
  const Planar stance_from = planarInBody(left ? step.from.right : step.from.left, !left);
  const Planar stance_to = planarInBody(left ? step.to.right : step.to.left, !left);
  const Planar swing_from = planarInBody(left ? step.from.left : step.from.right, left);
  const Planar swing_to = planarInBody(left ? step.to.left : step.to.right, left);
  // In the frame of the body at the step's start, fixed to the ground:
  const Planar ground_stance = stance_from;
  const Planar body_end = compose(ground_stance, inverse(stance_to));
  const auto bodyAt = [&](double s) {
    return Planar{body_end.x * s, body_end.y * s, body_end.yaw_deg * s};
  };
  const Planar lift_off = swing_from, touch_down = compose(body_end, swing_to);
  const double arc = smooth(swing_phase);
  const Planar swing_ground{lerp(lift_off.x, touch_down.x, arc), lerp(lift_off.y, touch_down.y, arc),
                            lerp(lift_off.yaw_deg, touch_down.yaw_deg, arc)};
  const Planar body = inverse(bodyAt(phase));
  const double stance_z = lerp(left ? step.from.right.z_m : step.from.left.z_m, left ? step.to.right.z_m : step.to.left.z_m, phase);
  FootPlacement stance = placementOf(compose(body, ground_stance), !left, stance_z);
  FootPlacement swing = placementOf(compose(body, swing_ground), left, 0);
  const FootPlacement& swing_start = left ? step.from.left : step.from.right;
  const FootPlacement& swing_end = left ? step.to.left : step.to.right;
  swing.z_m = lerp(swing_start.z_m, swing_end.z_m, phase) + p.step_height_m * std::sin(kPi * swing_phase);

  // The torso over the standing foot: both feet shift toward the swinging side.
  const double sway = p.sway_m * std::sin(kPi * phase) * (left ? 1 : -1);
  stance.y_m += sway;
  swing.y_m += sway;
  return left ? FeetPlacement{swing, stance} : FeetPlacement{stance, swing};
}

}  // namespace skillforge::gait
