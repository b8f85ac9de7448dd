// The thesis's neighbourhood (§3.3.4): a neighbour changes every variable by a random amount in
// [minChange, maxChange] for angles (and other reals) and [minChangeDelta, maxChangeDelta] for
// durations, then is clamped to the bounds. Shared by the local-search optimizers.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <skillforge/skillforge.hpp>

namespace skillforge::optimizers {

struct ChangeRanges {
  double min_change = -5.0, max_change = 5.0;             // angles and reals
  double min_change_delta = -0.3, max_change_delta = 0.3;  // durations, s

  static SettingsSchema schema() {
    return {
        {"minChange", Value(-5.0), "smallest change of an angle (deg) or real in a neighbour (negative)", -1e9, 0},
        {"maxChange", Value(5.0), "largest change of an angle (deg) or real in a neighbour (positive)", 0, 1e9},
        {"minChangeDelta", Value(-0.3), "smallest change of a duration in a neighbour, s (negative)", -1e9, 0},
        {"maxChangeDelta", Value(0.3), "largest change of a duration in a neighbour, s (positive)", 0, 1e9},
    };
  }
  static ChangeRanges from(const Settings& s) {
    ChangeRanges r{s.real("minChange"), s.real("maxChange"), s.real("minChangeDelta"), s.real("maxChangeDelta")};
    if (r.max_change - r.min_change <= 0 || r.max_change_delta - r.min_change_delta <= 0)
      throw InputError(s.at("maxChange").where.describe() +
                       ": the change ranges are empty: minChange < maxChange and minChangeDelta < maxChangeDelta");
    return r;
  }
  double lower(const ParameterSpec& p) const { return p.kind == ParameterKind::Duration ? min_change_delta : min_change; }
  double upper(const ParameterSpec& p) const { return p.kind == ParameterKind::Duration ? max_change_delta : max_change; }
  // A parameter's natural step: half its change range. Distances are measured in these.
  double scale(const ParameterSpec& p) const { return 0.5 * (upper(p) - lower(p)); }
};

// Each parameter's unit of step: with `thesis`, half its change range (the thesis's setting),
// otherwise its typical change (the search space's scale).
inline std::vector<double> stepScales(const SearchSpace& space, bool thesis, const ChangeRanges& ranges) {
  std::vector<double> scales;
  scales.reserve(space.size());
  for (const auto& p : space) scales.push_back(thesis ? ranges.scale(p) : typicalChange(p));
  return scales;
}

// Optional, beyond the thesis: the 1/5th success rule (Rechenberg) on the change ranges. After
// an improving move they grow by e^(1/3), after any other move they shrink by e^(-1/12): they
// stay put when one move in five improves, grow where the landscape is wide open and shrink as
// the search closes in, where fixed ranges can only hop around the optimum.
struct StepAdaptation {
  bool enabled = false;
  double factor = 1.0;  // multiplies the change ranges

  static SettingsSchema schema() {
    return {{"stepAdaptation", Value(false),
             "adapt the change ranges by the 1/5th success rule (false: the thesis's fixed ranges)"}};
  }
  static StepAdaptation from(const Settings& s) { return {s.flag("stepAdaptation")}; }

  void record(bool improved) {
    if (!enabled) return;
    factor *= std::exp(improved ? 1.0 / 3.0 : -1.0 / 12.0);
    factor = std::clamp(factor, 1e-9, 10.0);
  }
};

inline ParameterVector neighbour(const SearchSpace& space, const ParameterVector& x, const ChangeRanges& r,
                                 Random& random, double factor = 1.0) {
  ParameterVector y = x;
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += factor * random.uniform(r.lower(space[i]), r.upper(space[i]));
  return clampToBounds(space, y);
}

// A schema made of several.
inline SettingsSchema operator+(SettingsSchema a, const SettingsSchema& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `space`, if it has a parameter (a member initializer can check it before what depends on it).
inline const SearchSpace& requireParameters(const SearchSpace& space, const char* who) {
  if (space.empty()) throw InputError(std::string(who) + " needs at least one parameter to optimize");
  return space;
}

}  // namespace skillforge::optimizers
