// StepBehavior (thesis §2.3.1.1, eq. 2.1): a sequence of steps, each a set of target angles
// given at once (a step function). A step ends when every joint it moves is within its
// tolerance of its target, or when its timeout runs out.
//   <behavior name="Stand" type="StepBehavior">
//     <step name="crouch" timeout="1.0" tolerance="2.0">
//       <move id="llj3" angle="30" tolerance="1.5"/>
#include <array>
#include <cmath>
#include <set>

#include <skillforge/skillforge.hpp>

#include "behaviour_xml.hpp"
#include "timed_segments.hpp"
#include "tunable_fields.hpp"

namespace {

using namespace skillforge;
using skills::BehaviourXml;

constexpr double kDefaultTimeout = 1.0, kDefaultTolerance = 2.0;

struct Move {
  std::size_t joint;
  std::string id;
  double angle_deg;
  double tolerance_deg;
};

struct Step {
  std::string name;
  double timeout_s;
  double tolerance_deg;  // the step's default for its moves
  std::vector<Move> moves;
};

struct Behaviour {
  std::string name;
  std::vector<Step> steps;
};

// Eq. 2.1's completion rule: every joint of the step within its tolerance.
bool stepReached(const Step& step, const JointAngles& angles) {
  for (const auto& m : step.moves)
    if (std::abs(angles[m.joint] - m.angle_deg) > m.tolerance_deg) return false;
  return true;
}

class StepSkill final : public Skill {
 public:
  explicit StepSkill(Behaviour behaviour) : b_(std::move(behaviour)) {
    for (const auto& step : b_.steps)
      for (const auto& m : step.moves) used_[m.joint] = true;
  }
  std::string name() const override { return b_.name; }

  void start(const Perception& now) override {
    step_ = 0;
    step_start_time_ = now.time_s;
    held_ = now.joint_angle_deg;
    finished_ = false;
    stopping_ = false;
  }

  JointTargets execute(const Perception& now) override {
    while (!finished_) {
      const Step& step = b_.steps[step_];
      const bool timed_out = now.time_s - step_start_time_ >= step.timeout_s - 1e-9;
      if (!timed_out && !stepReached(step, now.joint_angle_deg)) break;
      for (const auto& m : step.moves) held_[m.joint] = m.angle_deg;
      step_start_time_ = now.time_s;
      if (step_ + 1 == b_.steps.size()) {
        finished_ = true;
      } else {
        step_ = stopping_ ? b_.steps.size() - 1 : step_ + 1;
        stopping_ = false;
      }
    }
    JointTargets out;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      out.active[j] = used_[j];
      out.angle_deg[j] = held_[j];
    }
    if (!finished_)
      for (const auto& m : b_.steps[step_].moves) out.angle_deg[m.joint] = m.angle_deg;
    return out;
  }

  bool finished() const override { return finished_; }
  // After the current step, the last step (the resting pose) runs.
  void stop() override { stopping_ = true; }

 private:
  Behaviour b_;
  std::array<bool, kJointCount> used_{};
  std::size_t step_ = 0;
  double step_start_time_ = 0;
  JointAngles held_{};
  bool finished_ = false, stopping_ = false;
};

class StepModel final : public SkillModel {
 public:
  static SettingsSchema schema() { return skills::TunableSelection::schema("steps"); }

  explicit StepModel(const SkillModelContext& context)
      : behaviour_(load(context.behaviour_file)),
        selection_(fields(behaviour_), context.settings, "steps", context.behaviour_file) {}

  std::string behaviourName() const override { return behaviour_.name; }
  const SearchSpace& parameters() const override { return selection_.space(); }
  std::unique_ptr<Skill> build(const ParameterVector& values) const override {
    return std::make_unique<StepSkill>(with(values));
  }

  std::string toXml(const ParameterVector& values) const override {
    const Behaviour b = with(values);
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<behavior name=\"" + b.name +
                      "\" type=\"StepBehavior\">\n";
    for (const auto& step : b.steps) {
      xml += "  <step name=\"" + step.name + "\" timeout=\"" + skills::xmlNumber(step.timeout_s) +
             "\" tolerance=\"" + skills::xmlNumber(step.tolerance_deg) + "\">\n";
      for (const auto& m : step.moves) {
        xml += "    <move id=\"" + m.id + "\" angle=\"" + skills::xmlNumber(m.angle_deg) + "\"";
        if (m.tolerance_deg != step.tolerance_deg) xml += " tolerance=\"" + skills::xmlNumber(m.tolerance_deg) + "\"";
        xml += "/>\n";
      }
      xml += "  </step>\n";
    }
    return xml + "</behavior>\n";
  }

 private:
  static Behaviour load(const std::string& file) {
    const BehaviourXml xml(file, "StepBehavior");
    xml.onlyChildren(xml.root(), "step");
    xml.onlyAttributes(xml.root(), {"name", "type"});
    Behaviour b{xml.name(), {}};
    std::set<std::string> names;
    for (const auto* e = xml.root().FirstChildElement("step"); e; e = e->NextSiblingElement("step")) {
      xml.onlyAttributes(*e, {"name", "timeout", "tolerance"});
      Step step;
      step.name = e->Attribute("name") ? e->Attribute("name") : "step" + std::to_string(b.steps.size());
      if (!names.insert(step.name).second)
        throw InputError(xml.where(*e) + ": a second step named '" + step.name + "'; step names must be unique");
      step.timeout_s = xml.duration(*e, "timeout", kDefaultTimeout);
      step.tolerance_deg = xml.duration(*e, "tolerance", kDefaultTolerance);
      xml.onlyChildren(*e, "move");
      std::set<std::size_t> joints;
      for (const auto* m = e->FirstChildElement("move"); m; m = m->NextSiblingElement("move")) {
        xml.onlyAttributes(*m, {"id", "angle", "tolerance"});
        Move move;
        move.joint = xml.joint(*m);
        move.id = m->Attribute("id");
        if (!joints.insert(move.joint).second)
          throw InputError(xml.where(*m) + ": joint '" + move.id + "' moves twice in step '" + step.name + "'");
        move.angle_deg = xml.angle(*m, move.joint);
        move.tolerance_deg = xml.duration(*m, "tolerance", step.tolerance_deg);
        step.moves.push_back(move);
      }
      b.steps.push_back(std::move(step));
    }
    if (b.steps.empty()) throw InputError(xml.where(xml.root()) + ": a StepBehavior needs at least one <step>");
    return b;
  }

  static std::vector<skills::TunableField> fields(const Behaviour& b) {
    return skills::timedSegmentFields(b.steps, &Step::timeout_s, "timeout");
  }

  Behaviour with(const ParameterVector& values) const {
    Behaviour b = behaviour_;
    skills::setTimedSegmentValues(b.steps, &Step::timeout_s, selection_.apply(values));
    return b;
  }

  Behaviour behaviour_;
  skills::TunableSelection selection_;
};

}  // namespace

SKILLFORGE_SKILL_MODEL_PLUGIN(StepModel, "step", "1.0.0",
                              "StepBehavior: target poses held until reached within tolerance or timed out (eq. 2.1)")
