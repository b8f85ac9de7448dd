// The trajectory maths of the behaviour models, free of XML and plugins, so tests can check
// them against the thesis's equations.
#pragma once

#include <cmath>

namespace skillforge::skills {

inline constexpr double kPi = 3.14159265358979323846;
inline double radians(double deg) { return deg * kPi / 180.0; }

// Eqs. 2.3-2.5: the angle at time t in [0, delta] of a slot going from theta_i to theta_f with
// sine phases phi_i, phi_f (degrees). Equal phases give the limit of the formula: a straight
// line. Past delta the slot holds theta_f.
inline double sineInterpolation(double theta_i, double theta_f, double phi_i_deg, double phi_f_deg,
                                double delta_s, double t_s) {
  if (t_s >= delta_s || delta_s <= 0) return theta_f;
  if (t_s <= 0) return theta_i;
  if (phi_i_deg == phi_f_deg) return theta_i + (theta_f - theta_i) * t_s / delta_s;
  const double phi_i = radians(phi_i_deg), phi_f = radians(phi_f_deg);
  const double amplitude = (theta_f - theta_i) / (std::sin(phi_f) - std::sin(phi_i));  // eq. 2.4
  const double offset = theta_i - amplitude * std::sin(phi_i);                          // eq. 2.5
  return amplitude * std::sin((phi_f - phi_i) / delta_s * t_s + phi_i) + offset;        // eq. 2.3
}

// A CPG pattern: offset + amplitude * sin(2 pi t / period + phase + leg phase), degrees.
inline double cpgPattern(double offset_deg, double amplitude_deg, double phase_deg, double leg_phase_deg,
                         double period_s, double t_s) {
  return offset_deg + amplitude_deg * std::sin(2 * kPi * t_s / period_s + radians(phase_deg + leg_phase_deg));
}

}  // namespace skillforge::skills
