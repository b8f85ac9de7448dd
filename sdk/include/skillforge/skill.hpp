// A behaviour model (step, slot, CPG): reads a behaviour file, exposes its optimizable
// parameters and builds, from a parameter vector, a skill the agent executes cycle by cycle.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "skillforge/parameters.hpp"
#include "skillforge/settings.hpp"
#include "skillforge/version.hpp"
#include "skillforge/world.hpp"

namespace skillforge {

struct PidGains {
  double kp = 0, ki = 0, kd = 0;
};

// What a skill wants this cycle: a target angle for some joints, optionally with its own gains
// (otherwise the joint controller's defaults apply). Joints not active are held where they are.
struct JointTargets {
  std::array<bool, kJointCount> active{};
  JointAngles angle_deg{};
  std::array<std::optional<PidGains>, kJointCount> gains{};
};

class SKILLFORGE_EXPORT Skill {
 public:
  virtual ~Skill() = default;
  virtual std::string name() const = 0;
  // Called once, with the perception of the cycle the skill starts in.
  virtual void start(const Perception& now) = 0;
  // Called once a cycle until finished().
  virtual JointTargets execute(const Perception& now) = 0;
  virtual bool finished() const = 0;
  // Asks the skill to end at its next stable point (a cyclic walk: the end of its step).
  virtual void stop() = 0;
};

struct SkillModelContext {
  const Settings& settings;       // which slots/joints to optimize, symmetries
  const std::string& behaviour_file;
};

class SKILLFORGE_EXPORT SkillModel {
 public:
  virtual ~SkillModel() = default;
  // The behaviour's name (its XML name attribute).
  virtual std::string behaviourName() const = 0;
  // The optimizable parameters, with the hand-made values as the initial point.
  virtual const SearchSpace& parameters() const = 0;
  // A skill that executes the behaviour with these parameter values.
  virtual std::unique_ptr<Skill> build(const ParameterVector& values) const = 0;
  // The behaviour with these values as XML that loads back to the same skill.
  virtual std::string toXml(const ParameterVector& values) const = 0;
};

}  // namespace skillforge
