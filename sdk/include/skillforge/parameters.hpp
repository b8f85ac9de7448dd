// The optimizable parameters of a problem: what an optimizer sees of a behaviour or a benchmark.
#pragma once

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

inline ParameterVector initialPoint(const SearchSpace& space) {
  ParameterVector x;
  x.reserve(space.size());
  for (const auto& p : space) x.push_back(p.initial);
  return x;
}

}  // namespace skillforge
