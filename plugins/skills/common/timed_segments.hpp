// The tunable fields of a model made of timed segments (slots, steps): each segment has one
// duration and one target angle per joint it moves. Segment is any struct with `name`, a
// duration member and `moves`, each with `joint` and `angle_deg`.
#pragma once

#include <string>
#include <vector>

#include <skillforge/joints.hpp>

#include "tunable_fields.hpp"

namespace skillforge::skills {

// Per segment, in order: its duration (key `duration_key`), then each move's angle (key: the
// joint's SimSpark name). A segment is its own symmetry group.
template <typename Segment>
std::vector<TunableField> timedSegmentFields(const std::vector<Segment>& segments, double Segment::*duration_s,
                                             const std::string& duration_key) {
  std::vector<TunableField> out;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& segment = segments[k];
    const int group = static_cast<int>(k);
    out.push_back({segment.name, duration_key, -1, group, duration_key, false, segment.*duration_s,
                   ParameterKind::Duration, 0.0, 1e9});
    for (const auto& m : segment.moves) {
      const JointInfo& j = kJoints[m.joint];
      out.push_back({segment.name, std::string(j.name), static_cast<int>(m.joint), group, "angle", true, m.angle_deg,
                     ParameterKind::Angle, j.min_deg, j.max_deg});
    }
  }
  return out;
}

// Writes field values, in timedSegmentFields()'s order, back into the segments.
template <typename Segment>
void setTimedSegmentValues(std::vector<Segment>& segments, double Segment::*duration_s,
                           const std::vector<double>& values) {
  std::size_t i = 0;
  for (auto& segment : segments) {
    segment.*duration_s = values[i++];
    for (auto& m : segment.moves) m.angle_deg = values[i++];
  }
}

}  // namespace skillforge::skills
