// The values of a behaviour that an optimizer may change, whatever the model: a slot's delta
// and its joints' angles, a step's timeout and angles, a CPG pattern's amplitude, offset,
// phase and period. The model lists its fields; this file turns the optimization config's
// selection (which segments, which joints, what is fixed, which joints mirror which) into a
// SearchSpace, and a parameter vector back into field values.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <skillforge/parameters.hpp>
#include <skillforge/settings.hpp>

namespace skillforge::skills {

struct TunableField {
  std::string segment;  // the slot, step or pattern it belongs to ("kickLegUp")
  std::string key;      // unique within the segment ("delta", "rlj4", "amplitude")
  int joint = -1;       // the joint it moves, or -1 (a duration of the segment)
  int group = 0;        // symmetry pairs fields of the same group (a slot; all CPG patterns)
  std::string role;     // pairs fields of the same meaning ("angle", "offset", ...)
  bool mirror_sign = true;  // a mirrored value takes the symmetry's sign (angles, not phases)
  double value = 0;
  ParameterKind kind = ParameterKind::Angle;
  double lower = 0, upper = 0;  // the widest bounds the model allows
};

struct Mirror {
  int joint;   // follows ...
  int leader;  // ... this joint
  double sign;
};

class TunableSelection {
 public:
  // The settings every skill model accepts; `segment_key` names the segments' list
  // ("slots", "steps", "patterns").
  static SettingsSchema schema(const std::string& segment_key);

  // Throws InputError (naming the setting's file:line) for a selection that names a segment
  // or joint the behaviour does not have, or a symmetry with nothing to pair.
  TunableSelection(std::vector<TunableField> fields, const Settings& settings,
                   const std::string& segment_key, const std::string& behaviour_file);

  const SearchSpace& space() const { return space_; }
  // Every field's value under these parameters: chosen fields take theirs, mirrored fields
  // their leader's times the sign, the rest keep the behaviour's own.
  std::vector<double> apply(const ParameterVector& values) const;
  const std::vector<TunableField>& fields() const { return fields_; }

 private:
  std::vector<TunableField> fields_;
  SearchSpace space_;
  std::vector<int> parameter_of_field_;  // -1: not optimized
  std::vector<int> leader_of_field_;     // -1: not mirrored
  std::vector<double> sign_of_field_;
};

}  // namespace skillforge::skills
