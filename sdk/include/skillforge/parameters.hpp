// The optimizable parameters of a problem: what an optimizer sees of a behaviour or a benchmark.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace skillforge {

enum class ParameterKind {
  Angle,     // a joint angle, degrees
  Duration,  // a time interval, seconds, never negative
  Real,      // anything else (benchmark coordinates, gains)
};

inline const char* toString(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::Angle: return "angle";
    case ParameterKind::Duration: return "duration";
    case ParameterKind::Real: return "real";
  }
  return "?";
}

struct ParameterSpec {
  std::string name;     // unique within a problem, e.g. "kickLegUp.rleg4" or "x3"
  double initial = 0;   // the starting point (the hand-made behaviour's value)
  double lower = 0;     // bounds, inclusive; lower <= initial <= upper
  double upper = 0;
  ParameterKind kind = ParameterKind::Real;
  // The parameter's typical change: how far a step of a local search goes, the spread of a
  // population around the start. A behaviour's parameters take the thesis's change ranges (5 deg
  // for an angle, 0.3 s for a duration), a benchmark's a fraction of its box. 0: not given, the
  // kind's default (typicalChange); otherwise 0 < scale <= upper - lower.
  double scale = 0;
};

using ParameterVector = std::vector<double>;
using SearchSpace = std::vector<ParameterSpec>;

// The nearest point inside the bounds.
inline ParameterVector clampToBounds(const SearchSpace& space, ParameterVector x) {
  for (std::size_t i = 0; i < x.size() && i < space.size(); ++i) {
    if (x[i] < space[i].lower) x[i] = space[i].lower;
    if (x[i] > space[i].upper) x[i] = space[i].upper;
  }
  return x;
}

// The thesis's change ranges' half-widths: what a parameter of a kind typically changes by.
constexpr double kAngleScaleDeg = 5.0;
constexpr double kDurationScaleS = 0.3;
constexpr double kRealScaleOfWidth = 0.1;  // a Real without a scale: a tenth of its bounds' width

// The scale an optimizer uses for `p`: its own, or its kind's default, never wider than the
// bounds (and 1 where the bounds are a single point, so a step is never 0).
inline double typicalChange(const ParameterSpec& p) {
  const double width = p.upper - p.lower;
  double s = p.scale;
  if (!(s > 0)) {
    switch (p.kind) {
      case ParameterKind::Angle: s = kAngleScaleDeg; break;
      case ParameterKind::Duration: s = kDurationScaleS; break;
      case ParameterKind::Real: s = kRealScaleOfWidth * width; break;
    }
  }
  if (width > 0) s = std::min(s, width);
  return s > 0 ? s : 1.0;
}

// Why `p`'s scale is not usable (empty when it is): negative, or wider than the bounds.
inline std::string scaleProblem(const ParameterSpec& p) {
  if (p.scale == 0) return {};
  if (!(p.scale > 0))
    return "parameter '" + p.name + "' has scale " + std::to_string(p.scale) + "; a scale must be > 0";
  if (p.scale > p.upper - p.lower)
    return "parameter '" + p.name + "' has scale " + std::to_string(p.scale) + ", wider than its bounds [" +
           std::to_string(p.lower) + ", " + std::to_string(p.upper) + "]";
  return {};
}

inline ParameterVector initialPoint(const SearchSpace& space) {
  ParameterVector x;
  x.reserve(space.size());
  for (const auto& p : space) x.push_back(p.initial);
  return x;
}

}  // namespace skillforge
