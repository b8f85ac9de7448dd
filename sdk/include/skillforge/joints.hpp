// The simulated NAO's 22 hinge joints (SimSpark type 0): names, effectors and limits.
// Joints are known by their SimSpark perceptor names (hj1, laj1, llj1, ...) and by the
// FCPortugal names of the thesis (head1, larm1, lleg1, ...). Angles are in degrees.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace skillforge {

constexpr std::size_t kJointCount = 22;

// SimSpark's hinge speed limit: a joint speed command is clamped to this (351.77 deg/s).
inline constexpr double kJointSpeedLimit_rad_s = 6.1395;

struct JointInfo {
  std::string_view name;      // SimSpark perceptor name: hj1
  std::string_view alias;     // thesis / FCPortugal name: head1
  std::string_view effector;  // SimSpark effector name: he1
  std::string_view what;      // human description
  double min_deg;
  double max_deg;
};

// In SimSpark's order; a joint's index here is its index in every joint array of the SDK.
inline constexpr std::array<JointInfo, kJointCount> kJoints{{
    {"hj1", "head1", "he1", "head yaw", -120, 120},
    {"hj2", "head2", "he2", "head pitch", -45, 45},
    {"laj1", "larm1", "lae1", "left shoulder pitch", -120, 120},
    {"laj2", "larm2", "lae2", "left shoulder roll", -1, 95},
    {"laj3", "larm3", "lae3", "left elbow yaw", -120, 120},
    {"laj4", "larm4", "lae4", "left elbow roll", -90, 1},
    {"raj1", "rarm1", "rae1", "right shoulder pitch", -120, 120},
    {"raj2", "rarm2", "rae2", "right shoulder roll", -95, 1},
    {"raj3", "rarm3", "rae3", "right elbow yaw", -120, 120},
    {"raj4", "rarm4", "rae4", "right elbow roll", -1, 90},
    {"llj1", "lleg1", "lle1", "left hip yaw-pitch", -90, 1},
    {"llj2", "lleg2", "lle2", "left hip roll", -25, 45},
    {"llj3", "lleg3", "lle3", "left hip pitch", -25, 100},
    {"llj4", "lleg4", "lle4", "left knee", -130, 1},
    {"llj5", "lleg5", "lle5", "left ankle pitch", -45, 75},
    {"llj6", "lleg6", "lle6", "left ankle roll", -45, 25},
    {"rlj1", "rleg1", "rle1", "right hip yaw-pitch", -90, 1},
    {"rlj2", "rleg2", "rle2", "right hip roll", -45, 25},
    {"rlj3", "rleg3", "rle3", "right hip pitch", -25, 100},
    {"rlj4", "rleg4", "rle4", "right knee", -130, 1},
    {"rlj5", "rleg5", "rle5", "right ankle pitch", -45, 75},
    {"rlj6", "rleg6", "rle6", "right ankle roll", -25, 45},
}};

// The index of a joint by either of its names, or nothing.
inline std::optional<std::size_t> jointIndex(std::string_view name) {
  for (std::size_t i = 0; i < kJointCount; ++i)
    if (kJoints[i].name == name || kJoints[i].alias == name) return i;
  return std::nullopt;
}

// "hj1 (head1), hj2 (head2), ...": for messages that list the valid names.
inline std::string validJointNames() {
  std::string out;
  for (const auto& j : kJoints) {
    if (!out.empty()) out += ", ";
    out += std::string(j.name) + " (" + std::string(j.alias) + ")";
  }
  return out;
}

using JointAngles = std::array<double, kJointCount>;  // degrees, in kJoints order

}  // namespace skillforge
