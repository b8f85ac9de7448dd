// The pieces of the thesis's fitness functions (§3.3.3): the bell of eq. 3.2, which the Lua
// scripts call too, and the shape its kick objectives (eq. 3.1, 3.3, 3.4) share.
#pragma once

#include <algorithm>
#include <cmath>

#include <skillforge/skillforge.hpp>

namespace skillforge::objectives {

// Equation 3.2: the normal density with mean mu and variance sigma2.
inline double bell(double x, double mu = 0.0, double sigma2 = 1.0) {
  constexpr double kPi = 3.14159265358979323846;
  return std::exp(-(x - mu) * (x - mu) / (2 * sigma2)) / std::sqrt(2 * kPi * sigma2);
}

// A thesis kick objective: `of_ball(x, y)`, a score of the ball's displacement (x forward,
// y left, m), per second of the behaviour. A kick after which the robot fell scores 0: it is of
// no use in a game.
template <typename OfBall>
double kickFitness(const ExperimentOutcome& e, OfBall&& of_ball) {
  if (e.fell) return 0.0;
  return of_ball(e.ball_displacement_m.x, e.ball_displacement_m.y) / std::max(e.behaviour_duration_s, 1e-3);
}

// A thesis kick objective with no settings, scoring `OfBall` by kickFitness: side_kick and
// forward_kick are each one formula.
template <double (*OfBall)(double x, double y)>
class SettingFreeKickObjective final : public Objective {
 public:
  static SettingsSchema schema() { return {}; }
  explicit SettingFreeKickObjective(const ObjectiveContext&) {}
  double score(const ExperimentOutcome& e) override { return kickFitness(e, OfBall); }
};

}  // namespace skillforge::objectives
