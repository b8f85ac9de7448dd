// What the fidelity tools (the server's recordings, its noisy runs) share to measure an outcome
// and to word a miss: the same distance, the same fixed decimals.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "experiment/experiment.hpp"

namespace skillforge::kernel {

// How far the experiment moved the ball, on the ground.
inline double ballDistance(const ExperimentOutcome& e) { return std::hypot(e.ball_displacement_m.x, e.ball_displacement_m.y); }

// `v` with `decimals` fixed decimals, as a miss prints it ("0.110").
inline std::string fixedNumber(double v, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << v;
  return out.str();
}

}  // namespace skillforge::kernel
