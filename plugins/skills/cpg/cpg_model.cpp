// CPGBehavior (thesis §2.3.1.3, table 2.2): a rhythmic pattern per joint,
//   angle(t) = offset + amplitude * sin(2 pi t / period + phase + leg phase),
// where the gait phase runs over one `period` and, as in the thesis, the left leg's joints lag
// the gait by 90 degrees and the right leg's lead it by 90 (legPhaseOffsets="true"), so the legs
// swing in antiphase. It runs for `cycles` gait periods or `duration` seconds; stop() ends it
// at the end of the current gait cycle, its stable point.
//   <behavior name="Walk" type="CPGBehavior" period="0.5" cycles="4">
//     <pattern id="llj3" offset="20" amplitude="10" phase="0"/>
#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include <skillforge/skillforge.hpp>

#include "behaviour_xml.hpp"
#include "trajectory.hpp"
#include "tunable_fields.hpp"

namespace {

using namespace skillforge;
using skills::BehaviourXml;

struct Pattern {
  std::size_t joint;
  std::string id;
  double offset_deg, amplitude_deg, phase_deg;
};

struct Behaviour {
  std::string name;
  double period_s;
  double duration_s;
  bool cycles_given;  // duration came from cycles="N": saved back the same way
  bool leg_phase_offsets;
  std::vector<Pattern> patterns;
};

double legPhase(const Behaviour& b, std::size_t joint) {
  if (!b.leg_phase_offsets) return 0;
  const std::string_view name = kJoints[joint].name;
  if (name.rfind("llj", 0) == 0) return -90;
  if (name.rfind("rlj", 0) == 0) return 90;
  return 0;
}

class CpgSkill final : public Skill {
 public:
  explicit CpgSkill(Behaviour behaviour) : b_(std::move(behaviour)) {}
  std::string name() const override { return b_.name; }

  void start(const Perception& now) override {
    start_time_ = now.time_s;
    end_s_ = b_.duration_s;
    last_t_ = 0;
    finished_ = false;
  }

  JointTargets execute(const Perception& now) override {
    const double t = now.time_s - start_time_ + kAgentCycle_s;
    last_t_ = t;
    JointTargets out;
    for (const auto& p : b_.patterns) {
      const JointInfo& j = kJoints[p.joint];
      out.active[p.joint] = true;
      out.angle_deg[p.joint] = std::clamp(
          skills::cpgPattern(p.offset_deg, p.amplitude_deg, p.phase_deg, legPhase(b_, p.joint), b_.period_s, std::min(t, end_s_)),
          j.min_deg, j.max_deg);
    }
    if (t >= end_s_ - 1e-9) finished_ = true;
    return out;
  }

  bool finished() const override { return finished_; }

  void stop() override {
    const double cycle_end = std::ceil(last_t_ / b_.period_s - 1e-9) * b_.period_s;
    end_s_ = std::min(end_s_, std::max(cycle_end, b_.period_s));
  }

 private:
  Behaviour b_;
  double start_time_ = 0, end_s_ = 0, last_t_ = 0;
  bool finished_ = false;

};

class CpgModel final : public SkillModel {
 public:
  static SettingsSchema schema() { return skills::TunableSelection::schema("patterns"); }

  explicit CpgModel(const SkillModelContext& context)
      : behaviour_(load(context.behaviour_file)),
        selection_(fields(behaviour_), context.settings, "patterns", context.behaviour_file) {}

  std::string behaviourName() const override { return behaviour_.name; }
  const SearchSpace& parameters() const override { return selection_.space(); }
  std::unique_ptr<Skill> build(const ParameterVector& values) const override {
    return std::make_unique<CpgSkill>(with(values));
  }

  std::string toXml(const ParameterVector& values) const override {
    const Behaviour b = with(values);
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<behavior name=\"" + b.name +
                      "\" type=\"CPGBehavior\" period=\"" + skills::xmlNumber(b.period_s) + "\"";
    if (b.cycles_given)
      xml += " cycles=\"" + skills::xmlNumber(std::round(b.duration_s / b.period_s)) + "\"";
    else
      xml += " duration=\"" + skills::xmlNumber(b.duration_s) + "\"";
    xml += std::string(" legPhaseOffsets=\"") + (b.leg_phase_offsets ? "true" : "false") + "\">\n";
    for (const auto& p : b.patterns)
      xml += "  <pattern id=\"" + p.id + "\" offset=\"" + skills::xmlNumber(p.offset_deg) + "\" amplitude=\"" +
             skills::xmlNumber(p.amplitude_deg) + "\" phase=\"" + skills::xmlNumber(p.phase_deg) + "\"/>\n";
    return xml + "</behavior>\n";
  }

 private:
  static Behaviour load(const std::string& file) {
    const BehaviourXml xml(file, "CPGBehavior");
    const auto& root = xml.root();
    xml.onlyChildren(root, "pattern");
    xml.onlyAttributes(root, {"name", "type", "period", "cycles", "duration", "legPhaseOffsets"});
    Behaviour b;
    b.name = xml.name();
    b.period_s = xml.duration(root, "period", 0, true);
    const bool has_cycles = root.Attribute("cycles") != nullptr, has_duration = root.Attribute("duration") != nullptr;
    if (has_cycles == has_duration)
      throw InputError(xml.where(root) + ": a CPGBehavior needs either cycles=\"N\" or duration=\"seconds\"");
    if (has_cycles) {
      const double cycles = xml.number(root, "cycles", 0, true);
      if (!(cycles >= 1) || cycles != std::round(cycles))
        throw InputError(xml.where(root) + ": cycles must be a whole number, 1 or more");
      b.duration_s = cycles * b.period_s;
    } else {
      b.duration_s = xml.duration(root, "duration", 0, true);
    }
    b.cycles_given = has_cycles;
    b.leg_phase_offsets = root.BoolAttribute("legPhaseOffsets", true);
    std::set<std::size_t> joints;
    for (const auto* e = root.FirstChildElement("pattern"); e; e = e->NextSiblingElement("pattern")) {
      xml.onlyAttributes(*e, {"id", "offset", "amplitude", "phase"});
      Pattern p;
      p.joint = xml.joint(*e);
      p.id = e->Attribute("id");
      if (!joints.insert(p.joint).second)
        throw InputError(xml.where(*e) + ": a second pattern for joint '" + p.id + "'");
      p.offset_deg = xml.angle(*e, p.joint, "offset", false, 0.0);
      p.amplitude_deg = xml.number(*e, "amplitude", 0, true);
      p.phase_deg = xml.number(*e, "phase", 0);
      const JointInfo& j = kJoints[p.joint];
      if (std::abs(p.amplitude_deg) > j.max_deg - j.min_deg)
        throw InputError(xml.where(*e) + ": amplitude " + skills::xmlNumber(p.amplitude_deg) + " exceeds the range of " +
                         std::string(j.name) + " (" + skills::xmlNumber(j.max_deg - j.min_deg) + " degrees)");
      b.patterns.push_back(p);
    }
    if (b.patterns.empty()) throw InputError(xml.where(root) + ": a CPGBehavior needs at least one <pattern>");
    return b;
  }

  static std::vector<skills::TunableField> fields(const Behaviour& b) {
    std::vector<skills::TunableField> out;
    out.push_back({"gait", "period", -1, 0, "period", false, b.period_s, ParameterKind::Duration, 0.0, 1e9});
    for (const auto& p : b.patterns) {
      const JointInfo& j = kJoints[p.joint];
      const std::string segment(j.name);
      const int joint = static_cast<int>(p.joint);
      const double range = j.max_deg - j.min_deg;
      out.push_back({segment, "offset", joint, 0, "offset", true, p.offset_deg, ParameterKind::Angle, j.min_deg, j.max_deg});
      out.push_back({segment, "amplitude", joint, 0, "amplitude", true, p.amplitude_deg, ParameterKind::Angle, -range, range});
      out.push_back({segment, "phase", joint, 0, "phase", false, p.phase_deg, ParameterKind::Angle, -180.0, 180.0});
    }
    return out;
  }

  Behaviour with(const ParameterVector& values) const {
    const std::vector<double> v = selection_.apply(values);
    Behaviour b = behaviour_;
    const double cycles = b.duration_s / b.period_s;
    b.period_s = v[0];
    if (b.cycles_given) b.duration_s = cycles * b.period_s;
    std::size_t i = 1;
    for (auto& p : b.patterns) {
      p.offset_deg = v[i++];
      p.amplitude_deg = v[i++];
      p.phase_deg = v[i++];
    }
    return b;
  }

  Behaviour behaviour_;
  skills::TunableSelection selection_;
};

}  // namespace

SKILLFORGE_SKILL_MODEL_PLUGIN(CpgModel, "cpg", "1.0.0",
                              "CPGBehavior: per-joint rhythmic patterns with gait and leg phases (table 2.2)")
