// GaitBehavior: a walking gait in foot space (gait_pattern.hpp), turned into joint angles by the
// legs' inverse kinematics each cycle. Beyond the thesis's joint-space CPG: a foot trajectory
// keeps the soles flat and the hips at a set height whatever the step, so the same few numbers
// describe a walk, a side step or a turn, and an optimizer tunes those numbers.
//   <behavior name="Front" type="GaitBehavior" cycles="1">
//     <gait stepTime="0.25" stepX="2" stepHeight="2" sway="2.5" hipHeight="19" lean="5"/>
//   </behavior>
// Every attribute of <gait> is optional (the defaults are GaitParameters' and Behaviour's) and
// optimizable as "gait.<attribute>"; lengths are in cm, doubleSupport in % of a step. One run is
// `cycles` cycles of two steps; stop() ends it after the current cycle, with both feet down.
#include <algorithm>
#include <cmath>

#include <skillforge/skillforge.hpp>

#include "behaviour_xml.hpp"
#include "gait_pattern.hpp"
#include "tunable_fields.hpp"

namespace {

using namespace skillforge;
using gait::FeetPlacement;
using gait::GaitParameters;
using gait::Side;
using skills::BehaviourXml;

struct Behaviour {
  std::string name;
  GaitParameters gait;
  double gain = 40;  // the leg joints' kp, 1/s
  // Balance feedback: the ankles' pitch and roll move by this much (deg) per 100 deg/s of the
  // gyroscope's pitch and roll rate, against the torso's tipping (the sign is the optimizer's).
  double pitch_feedback = 0, roll_feedback = 0;
};

// The attributes of <gait>: the pattern's, then the joint gain and the balance feedback. They
// are in units whose steps are alike for an optimizer (a centimetre, a degree, a percent of a
// step, a hundredth of a second all matter about as much); the bounds are what the legs can make.
struct GaitAttribute {
  const char* name;
  double* (*field)(Behaviour&);
  double to_si;  // the attribute's unit in the field's SI unit
  ParameterKind kind;
  double lower, upper;  // in the attribute's unit
  const char* what;

  double get(Behaviour& b) const { return *field(b) / to_si; }
  void set(Behaviour& b, double value) const { *field(b) = value * to_si; }
};

const std::vector<GaitAttribute>& attributes() {
  using K = ParameterKind;
  static const std::vector<GaitAttribute> list = {
      {"stepTime", [](Behaviour& b) { return &b.gait.step_time_s; }, 1, K::Duration, 0.06, 2.0, "s per step"},
      {"stepX", [](Behaviour& b) { return &b.gait.step_x_m; }, 0.01, K::Real, -8, 8, "cm, each foot's forward offset at landing"},
      {"stepY", [](Behaviour& b) { return &b.gait.step_y_m; }, 0.01, K::Real, -15, 15, "cm sideways per cycle"},
      {"turn", [](Behaviour& b) { return &b.gait.turn_deg; }, 1, K::Real, -60, 60, "deg per cycle"},
      {"stepHeight", [](Behaviour& b) { return &b.gait.step_height_m; }, 0.01, K::Real, 0, 6, "cm"},
      {"sway", [](Behaviour& b) { return &b.gait.sway_m; }, 0.01, K::Real, 0, 6, "cm"},
      {"hipHeight", [](Behaviour& b) { return &b.gait.hip_height_m; }, 0.01, K::Real, 14, 21.5, "cm, ankles below the hips"},
      {"lean", [](Behaviour& b) { return &b.gait.lean_deg; }, 1, K::Real, -15, 25, "deg"},
      {"doubleSupport", [](Behaviour& b) { return &b.gait.double_support; }, 0.01, K::Real, 0, 80, "% of a step"},
      {"footSpread", [](Behaviour& b) { return &b.gait.foot_spread_m; }, 0.01, K::Real, -1, 5, "cm"},
      {"gain", [](Behaviour& b) { return &b.gain; }, 1, K::Real, 5, 200, "1/s, the leg joints' kp"},
      {"pitchFeedback", [](Behaviour& b) { return &b.pitch_feedback; }, 1, K::Real, -30, 30,
       "deg of ankle pitch per 100 deg/s of pitch rate"},
      {"rollFeedback", [](Behaviour& b) { return &b.roll_feedback; }, 1, K::Real, -30, 30,
       "deg of ankle roll per 100 deg/s of roll rate"},
  };
  return list;
}

// A leg's six joints follow each other in kJoints, from its hip yaw-pitch joint.
const std::size_t kFirstLeftLeg = *jointIndex("llj1"), kFirstRightLeg = *jointIndex("rlj1");

gait::LegAngles legOf(const JointAngles& a, std::size_t first) {
  gait::LegAngles out{};
  for (std::size_t i = 0; i < 6; ++i) out[i] = a[first + i];
  return out;
}

class GaitSkill final : public Skill {
 public:
  explicit GaitSkill(Behaviour behaviour) : b_(std::move(behaviour)) {}
  std::string name() const override { return b_.name; }

  void start(const Perception& now) override {
    const double lean = b_.gait.lean_deg;
    const FeetPlacement feet{gait::legForward(Side::Left, legOf(now.joint_angle_deg, kFirstLeftLeg), lean),
                             gait::legForward(Side::Right, legOf(now.joint_angle_deg, kFirstRightLeg), lean)};
    pattern_.emplace(b_.gait, feet);
    start_time_ = now.time_s;
    end_s_ = pattern_->duration_s();
    finished_ = false;
    last_t_ = 0;
  }

  JointTargets execute(const Perception& now) override {
    const double t = std::min(now.time_s - start_time_ + kAgentCycle_s, end_s_);
    last_t_ = t;
    const FeetPlacement feet = pattern_->at(t);
    const double lean = b_.gait.lean_deg;
    JointTargets out;
    gait::LegAngles left = gait::legInverse(Side::Left, feet.left, lean);
    gait::LegAngles right = gait::legInverse(Side::Right, feet.right, lean);
    for (gait::LegAngles* leg : {&left, &right}) {
      (*leg)[4] += b_.pitch_feedback * now.gyro_deg_s.y / 100;
      (*leg)[5] += b_.roll_feedback * now.gyro_deg_s.x / 100;
    }
    put(out, kFirstLeftLeg, left);
    put(out, kFirstRightLeg, right);
    for (const auto& [joint, angle] : kArms) {
      const std::size_t j = *jointIndex(joint);
      out.active[j] = true;
      out.angle_deg[j] = angle;
    }
    if (t >= end_s_ - 1e-9) finished_ = true;
    return out;
  }

  bool finished() const override { return finished_; }

  void stop() override {
    const double cycle = 2 * b_.gait.step_time_s;
    end_s_ = std::min(end_s_, std::max(cycle, std::ceil(last_t_ / cycle - 1e-9) * cycle));
  }

 private:
  // The arms hang as in stand.xml.
  static constexpr std::pair<const char*, double> kArms[4] = {{"laj1", -90}, {"raj1", -90}, {"laj2", 10}, {"raj2", -10}};

  void put(JointTargets& out, std::size_t first, const gait::LegAngles& leg) const {
    for (std::size_t i = 0; i < 6; ++i) {
      const JointInfo& j = kJoints[first + i];
      out.active[first + i] = true;
      out.angle_deg[first + i] = std::clamp(leg[i], j.min_deg, j.max_deg);
      out.gains[first + i] = PidGains{b_.gain, 0, 0};
    }
  }

  Behaviour b_;
  std::optional<gait::GaitPattern> pattern_;
  double start_time_ = 0, end_s_ = 0, last_t_ = 0;
  bool finished_ = false;
};

class GaitModel final : public SkillModel {
 public:
  static SettingsSchema schema() { return skills::TunableSelection::schema("segments"); }

  explicit GaitModel(const SkillModelContext& context)
      : behaviour_(load(context.behaviour_file)),
        selection_(fields(behaviour_), context.settings, "segments", context.behaviour_file) {}

  std::string behaviourName() const override { return behaviour_.name; }
  const SearchSpace& parameters() const override { return selection_.space(); }
  std::unique_ptr<Skill> build(const ParameterVector& values) const override {
    return std::make_unique<GaitSkill>(with(values));
  }

  std::string toXml(const ParameterVector& values) const override {
    Behaviour b = with(values);
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<behavior name=\"" + b.name +
                      "\" type=\"GaitBehavior\" cycles=\"" + std::to_string(b.gait.cycles) + "\">\n  <gait";
    for (const auto& a : attributes()) xml += std::string(" ") + a.name + "=\"" + skills::xmlNumber(a.get(b)) + "\"";
    return xml + "/>\n</behavior>\n";
  }

 private:
  static Behaviour load(const std::string& file) {
    const BehaviourXml xml(file, "GaitBehavior");
    const auto& root = xml.root();
    xml.onlyChildren(root, "gait");
    xml.onlyAttributes(root, {"name", "type", "cycles"});
    Behaviour b;
    b.name = xml.name();
    const double cycles = xml.number(root, "cycles", 1);
    if (cycles < 1 || cycles != std::round(cycles) || cycles > 1000)
      throw InputError(xml.where(root) + ": cycles must be a whole number from 1 to 1000");
    b.gait.cycles = static_cast<int>(cycles);
    const auto* g = root.FirstChildElement("gait");
    if (!g) throw InputError(xml.where(root) + ": a GaitBehavior needs a <gait .../> element");
    if (g->NextSiblingElement("gait")) throw InputError(xml.where(*g->NextSiblingElement("gait")) + ": a second <gait>");
    std::vector<const char*> names;
    for (const auto& a : attributes()) names.push_back(a.name);
    xml.onlyAttributes(*g, names);
    for (const auto& a : attributes()) {
      const double v = xml.number(*g, a.name, a.get(b));
      if (v < a.lower || v > a.upper)
        throw InputError(xml.where(*g) + ": " + a.name + " = " + skills::xmlNumber(v) + " is outside [" +
                         skills::xmlNumber(a.lower) + ", " + skills::xmlNumber(a.upper) + "] (" + a.what + ")");
      a.set(b, v);
    }
    return b;
  }

  static std::vector<skills::TunableField> fields(Behaviour b) {
    std::vector<skills::TunableField> out;
    for (const auto& a : attributes())
      out.push_back({"gait", a.name, -1, 0, a.name, false, a.get(b), a.kind, a.lower, a.upper});
    return out;
  }

  Behaviour with(const ParameterVector& values) const {
    const std::vector<double> v = selection_.apply(values);
    Behaviour b = behaviour_;
    for (std::size_t i = 0; i < attributes().size(); ++i) attributes()[i].set(b, v[i]);
    return b;
  }

  Behaviour behaviour_;
  skills::TunableSelection selection_;
};

}  // namespace

SKILLFORGE_SKILL_MODEL_PLUGIN(GaitModel, "gait", "1.0.0",
                              "GaitBehavior: a walk, side step or turn as foot trajectories and leg IK")
