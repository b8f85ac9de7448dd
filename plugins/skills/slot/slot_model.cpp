// SlotBehavior (thesis §2.3.1.2): a sequence of slots, each a duration `delta` in which some
// joints move, in parallel, from their angle at the slot's start to the slot's target angle
// along a sine (eqs. 2.3-2.5). Listing 2.1's format:
//   <behavior name="KickRight" type="SlotBehavior">
//     <slot name="kickLegUp" delta="0.5" phaseStart="-90" phaseEnd="90">
//       <move id="rleg3" angle="20" kp="..." ki="..." kd="..."/>
#include <array>
#include <optional>
#include <set>

#include <skillforge/skillforge.hpp>

#include "behaviour_xml.hpp"
#include "trajectory.hpp"
#include "timed_segments.hpp"
#include "tunable_fields.hpp"

namespace {

using namespace skillforge;
using skills::BehaviourXml;

constexpr double kDefaultPhaseStart = -90, kDefaultPhaseEnd = 90;  // zero speed at both ends

struct Move {
  std::size_t joint;
  std::string id;  // as written in the file, so a saved behaviour reads like its source
  double angle_deg;
  std::optional<PidGains> gains;
};

struct Slot {
  std::string name;
  double delta_s;
  double phase_start_deg, phase_end_deg;
  std::vector<Move> moves;
};

struct Behaviour {
  std::string name;
  std::vector<Slot> slots;
};

class SlotSkill final : public Skill {
 public:
  explicit SlotSkill(Behaviour behaviour) : b_(std::move(behaviour)) {
    for (const auto& slot : b_.slots)
      for (const auto& m : slot.moves) used_[m.joint] = true;
  }
  std::string name() const override { return b_.name; }

  void start(const Perception& now) override {
    slot_ = 0;
    slot_start_time_ = now.time_s;
    finished_ = false;
    stopping_ = false;
    // A joint's first slot starts from the angle it has now; every later slot from where the
    // joint's previous move ended.
    from_ = now.joint_angle_deg;
    gains_.fill(std::nullopt);
  }

  JointTargets execute(const Perception& now) override {
    // The target for the end of this cycle.
    double t = now.time_s - slot_start_time_ + kAgentCycle_s;
    while (!finished_ && t >= b_.slots[slot_].delta_s - 1e-9) {
      const bool last = slot_ + 1 == b_.slots.size();
      if (last) break;
      endSlot();
      t -= b_.slots[slot_ - 1].delta_s;
      slot_start_time_ += b_.slots[slot_ - 1].delta_s;
      if (stopping_ && slot_ + 1 < b_.slots.size()) {  // stop(): go straight to the resetting last slot
        slot_ = b_.slots.size() - 1;
        stopping_ = false;
      }
    }
    const Slot& slot = b_.slots[slot_];
    JointTargets out;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      out.active[j] = used_[j];
      out.angle_deg[j] = from_[j];
      out.gains[j] = gains_[j];
    }
    for (const auto& m : slot.moves) {
      out.angle_deg[m.joint] = skills::sineInterpolation(from_[m.joint], m.angle_deg, slot.phase_start_deg,
                                                         slot.phase_end_deg, slot.delta_s, t);
      out.gains[m.joint] = m.gains;
    }
    if (slot_ + 1 == b_.slots.size() && t >= slot.delta_s - 1e-9) finished_ = true;
    return out;
  }

  bool finished() const override { return finished_; }

  // A kick has one stable point before its end: the resetting last slot. The current slot
  // ends as planned, then the last one runs.
  void stop() override { stopping_ = true; }

 private:
  void endSlot() {
    for (const auto& m : b_.slots[slot_].moves) {
      from_[m.joint] = m.angle_deg;
      gains_[m.joint] = m.gains;
    }
    ++slot_;
  }

  Behaviour b_;
  std::array<bool, kJointCount> used_{};
  std::size_t slot_ = 0;
  double slot_start_time_ = 0;
  JointAngles from_{};
  std::array<std::optional<PidGains>, kJointCount> gains_{};
  bool finished_ = false, stopping_ = false;
};

class SlotModel final : public SkillModel {
 public:
  static SettingsSchema schema() { return skills::TunableSelection::schema("slots"); }

  explicit SlotModel(const SkillModelContext& context)
      : behaviour_(load(context.behaviour_file)),
        selection_(fields(behaviour_), context.settings, "slots", context.behaviour_file) {}

  std::string behaviourName() const override { return behaviour_.name; }
  const SearchSpace& parameters() const override { return selection_.space(); }
  std::unique_ptr<Skill> build(const ParameterVector& values) const override {
    return std::make_unique<SlotSkill>(with(values));
  }

  std::string toXml(const ParameterVector& values) const override {
    const Behaviour b = with(values);
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<behavior name=\"" + b.name +
                      "\" type=\"SlotBehavior\">\n";
    for (const auto& slot : b.slots) {
      xml += "  <slot name=\"" + slot.name + "\" delta=\"" + skills::xmlNumber(slot.delta_s) + "\"";
      if (slot.phase_start_deg != kDefaultPhaseStart || slot.phase_end_deg != kDefaultPhaseEnd)
        xml += " phaseStart=\"" + skills::xmlNumber(slot.phase_start_deg) + "\" phaseEnd=\"" +
               skills::xmlNumber(slot.phase_end_deg) + "\"";
      xml += ">\n";
      for (const auto& m : slot.moves) {
        xml += "    <move id=\"" + m.id + "\" angle=\"" + skills::xmlNumber(m.angle_deg) + "\"";
        if (m.gains)
          xml += " kp=\"" + skills::xmlNumber(m.gains->kp) + "\" ki=\"" + skills::xmlNumber(m.gains->ki) +
                 "\" kd=\"" + skills::xmlNumber(m.gains->kd) + "\"";
        xml += "/>\n";
      }
      xml += "  </slot>\n";
    }
    return xml + "</behavior>\n";
  }

 private:
  static Behaviour load(const std::string& file) {
    const BehaviourXml xml(file, "SlotBehavior");
    xml.onlyChildren(xml.root(), "slot");
    xml.onlyAttributes(xml.root(), {"name", "type"});
    Behaviour b{xml.name(), {}};
    std::set<std::string> names;
    for (const auto* e = xml.root().FirstChildElement("slot"); e; e = e->NextSiblingElement("slot")) {
      xml.onlyAttributes(*e, {"name", "delta", "phaseStart", "phaseEnd"});
      Slot slot;
      slot.name = e->Attribute("name") ? e->Attribute("name") : "slot" + std::to_string(b.slots.size());
      if (!names.insert(slot.name).second)
        throw InputError(xml.where(*e) + ": a second slot named '" + slot.name + "'; slot names must be unique");
      slot.delta_s = xml.duration(*e, "delta", 0, true);
      slot.phase_start_deg = xml.number(*e, "phaseStart", kDefaultPhaseStart);
      slot.phase_end_deg = xml.number(*e, "phaseEnd", kDefaultPhaseEnd);
      if (slot.phase_start_deg != slot.phase_end_deg &&
          std::abs(std::sin(skills::radians(slot.phase_end_deg)) - std::sin(skills::radians(slot.phase_start_deg))) < 1e-6)
        throw InputError(xml.where(*e) + ": phaseStart and phaseEnd have equal sines: the slot would end where it "
                                         "started (equal phases give a straight line)");
      xml.onlyChildren(*e, "move");
      std::set<std::size_t> joints;
      for (const auto* m = e->FirstChildElement("move"); m; m = m->NextSiblingElement("move")) {
        xml.onlyAttributes(*m, {"id", "angle", "kp", "ki", "kd"});
        Move move;
        move.joint = xml.joint(*m);
        move.id = m->Attribute("id");
        if (!joints.insert(move.joint).second)
          throw InputError(xml.where(*m) + ": joint '" + move.id + "' moves twice in slot '" + slot.name + "'");
        move.angle_deg = xml.angle(*m, move.joint);
        if (m->Attribute("kp") || m->Attribute("ki") || m->Attribute("kd"))
          move.gains = PidGains{xml.number(*m, "kp", 0), xml.number(*m, "ki", 0), xml.number(*m, "kd", 0)};
        slot.moves.push_back(move);
      }
      b.slots.push_back(std::move(slot));
    }
    if (b.slots.empty()) throw InputError(xml.where(xml.root()) + ": a SlotBehavior needs at least one <slot>");
    return b;
  }

  static std::vector<skills::TunableField> fields(const Behaviour& b) {
    return skills::timedSegmentFields(b.slots, &Slot::delta_s, "delta");
  }

  Behaviour with(const ParameterVector& values) const {
    Behaviour b = behaviour_;
    skills::setTimedSegmentValues(b.slots, &Slot::delta_s, selection_.apply(values));
    return b;
  }

  Behaviour behaviour_;
  skills::TunableSelection selection_;
};

}  // namespace

SKILLFORGE_SKILL_MODEL_PLUGIN(SlotModel, "slot", "1.0.0",
                              "SlotBehavior: timed slots of joint moves with sine interpolation (eqs. 2.3-2.5)")
