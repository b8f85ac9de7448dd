#include <cmath>

#include "skill_fixture.hpp"

using namespace skillforge;
using namespace skillforge::test;

namespace {
const std::string kOneSlot = R"(<behavior name="Lift" type="SlotBehavior">
  <slot name="up" delta="0.4">
    <move id="llj3" angle="20"/>
  </slot>
</behavior>)";

std::string slotWithPhases(double phi_i, double phi_f) {
  return "<behavior name=\"L\" type=\"SlotBehavior\"><slot name=\"up\" delta=\"0.4\" phaseStart=\"" +
         std::to_string(phi_i) + "\" phaseEnd=\"" + std::to_string(phi_f) + "\"><move id=\"llj3\" angle=\"20\"/></slot></behavior>";
}
}  // namespace

using SlotModel = SkillModelTest;

// Eqs. 2.3-2.5 by hand. phi = (-90, 90) deg, theta 0 -> 20, delta 0.4:
// A = 20 / (sin 90 - sin -90) = 10, alpha = 0 - 10 sin(-90) = 10,
// f(0.1) = 10 sin(pi/0.4 * 0.1 - pi/2) + 10 = 10 - 10 sin(pi/4) = 2.928932...
TEST_F(SlotModel, SineInterpolationMatchesTheThesisEquations) {
  auto model = load("slot", kOneSlot);
  auto skill = model->build(initialPoint(model->parameters()));
  skill->start(at(10.0));
  // execute() gives the target for the end of its cycle: at time 10.08 the target is f(0.1).
  EXPECT_NEAR(skill->execute(at(10.08)).angle_deg[J("llj3")], 2.9289321881, 1e-9);
  EXPECT_NEAR(skill->execute(at(10.18)).angle_deg[J("llj3")], 10.0, 1e-9);  // f(0.2): half way
  EXPECT_NEAR(skill->execute(at(10.28)).angle_deg[J("llj3")], 17.0710678119, 1e-9);
  EXPECT_FALSE(skill->finished());
  EXPECT_NEAR(skill->execute(at(10.38)).angle_deg[J("llj3")], 20.0, 1e-9);
  EXPECT_TRUE(skill->finished());
}

TEST_F(SlotModel, OtherPhasesAndTheLinearCase) {
  {  // phi (0, 90): A = 20, alpha = 0, f(0.2) = 20 sin(pi/4) = 14.142136
    auto model = load("slot", slotWithPhases(0, 90));
    auto skill = model->build(initialPoint(model->parameters()));
    skill->start(at(0));
    EXPECT_NEAR(skill->execute(at(0.18)).angle_deg[J("llj3")], 14.1421356237, 1e-9);
  }
  {  // equal phases: the limit of eq. 2.3 is a straight line, f(0.1) = 5
    auto model = load("slot", slotWithPhases(30, 30));
    auto skill = model->build(initialPoint(model->parameters()));
    skill->start(at(0));
    EXPECT_NEAR(skill->execute(at(0.08)).angle_deg[J("llj3")], 5.0, 1e-9);
  }
}

TEST_F(SlotModel, SlotsChainFromTheirPredecessorsTargets) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot name="a" delta="0.1"><move id="llj3" angle="20" kp="3" ki="0" kd="0.5"/></slot>
    <slot name="b" delta="0.1"><move id="llj3" angle="-10"/><move id="lleg4" angle="-40"/></slot>
  </behavior>)");
  auto skill = model->build(initialPoint(model->parameters()));
  JointAngles start{};
  start[J("llj3")] = 4;   // where the robot is
  start[J("llj4")] = -8;
  skill->start(at(0, start));
  auto first = skill->execute(at(0.0, start));
  EXPECT_TRUE(first.active[J("llj3")]);
  EXPECT_TRUE(first.active[J("llj4")]);       // moved later: held at its start angle until then
  EXPECT_NEAR(first.angle_deg[J("llj4")], -8, 1e-12);
  EXPECT_FALSE(first.active[J("hj1")]);      // never moved: not commanded
  ASSERT_TRUE(first.gains[J("llj3")].has_value());
  EXPECT_DOUBLE_EQ(first.gains[J("llj3")]->kp, 3);
  // Slot b's llj3 starts from slot a's target (20), not from the perception; at b's middle
  // (t = 0.15) the default phases give the mean: (20 + -10) / 2 = 5. llj4 goes -8 -> -40: -24.
  const auto mid = skill->execute(at(0.13, start));
  EXPECT_NEAR(mid.angle_deg[J("llj3")], 5.0, 1e-9);
  EXPECT_NEAR(mid.angle_deg[J("llj4")], -24.0, 1e-9);
}

TEST_F(SlotModel, FinishesAfterTheSumOfItsDeltas) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot delta="0.1"><move id="llj3" angle="20"/></slot><slot delta="0.06"><move id="llj3" angle="0"/></slot>
  </behavior>)");
  auto skill = model->build(initialPoint(model->parameters()));
  skill->start(at(0));
  int cycles = 0;
  while (!skill->finished() && cycles < 100) skill->execute(at(0.02 * cycles++));
  EXPECT_EQ(cycles, 8);  // 0.16 s of 20 ms cycles
}

// A slot longer than maxDuration (2 s) runs as written, its range widened to hold it: it was cut
// to 2 s without a word (issue #24).
TEST_F(SlotModel, ASlotLongerThanMaxDurationRunsAsWritten) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot delta="3.5"><move id="llj3" angle="20"/></slot>
  </behavior>)");
  EXPECT_DOUBLE_EQ(model->parameters()[0].upper, 3.5);
  auto skill = model->build(initialPoint(model->parameters()));
  skill->start(at(0));
  int cycles = 0;
  while (!skill->finished() && cycles < 1000) skill->execute(at(0.02 * cycles++));
  EXPECT_EQ(cycles, 175);  // 3.5 s of 20 ms cycles
}

TEST_F(SlotModel, StopEndsTheCurrentSlotThenRunsTheLast) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot name="a" delta="0.1"><move id="llj3" angle="20"/></slot>
    <slot name="b" delta="1.0"><move id="llj3" angle="50"/></slot>
    <slot name="reset" delta="0.1"><move id="llj3" angle="0"/></slot>
  </behavior>)");
  auto skill = model->build(initialPoint(model->parameters()));
  skill->start(at(0));
  skill->execute(at(0));
  skill->stop();
  int cycles = 1;
  double last = 0;
  while (!skill->finished() && cycles < 100) last = skill->execute(at(0.02 * cycles++)).angle_deg[J("llj3")];
  EXPECT_EQ(cycles, 10);  // slot a (5 cycles) then reset (5), slot b skipped
  EXPECT_NEAR(last, 0.0, 1e-9);
}

TEST_F(SlotModel, ParametersAreDeltasAndAnglesWithBounds) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot name="a" delta="0.3"><move id="lleg3" angle="20"/><move id="rlj6" angle="-10"/></slot>
  </behavior>)", "angleWindow = 15.0;");
  const SearchSpace& space = model->parameters();
  ASSERT_EQ(space.size(), 3u);
  EXPECT_EQ(space[0].name, "a.delta");
  EXPECT_EQ(space[0].kind, ParameterKind::Duration);
  EXPECT_DOUBLE_EQ(space[0].initial, 0.3);
  EXPECT_DOUBLE_EQ(space[0].lower, 0.02);
  EXPECT_DOUBLE_EQ(space[0].upper, 2.0);
  EXPECT_EQ(space[1].name, "a.llj3");  // SimSpark names, whatever the file used
  EXPECT_DOUBLE_EQ(space[1].lower, 5);
  EXPECT_DOUBLE_EQ(space[1].upper, 35);
  EXPECT_EQ(space[2].name, "a.rlj6");
  EXPECT_DOUBLE_EQ(space[2].lower, -25);  // the joint limit is tighter than the window
  EXPECT_DOUBLE_EQ(space[2].upper, 5);
}

TEST_F(SlotModel, SelectionChoosesSlotsJointsAndFixedValues) {
  const std::string xml = R"(<behavior name="K" type="SlotBehavior">
    <slot name="reset" delta="0.1"><move id="llj3" angle="0"/></slot>
    <slot name="kick" delta="0.2"><move id="llj3" angle="30"/><move id="llj4" angle="-30"/><move id="laj1" angle="-90"/></slot>
  </behavior>)";
  auto model = load("slot", xml, "slots = [\"kick\"]; joints = [\"lleg3\", \"lleg4\"]; fixed = [\"kick.lleg4\"];");
  std::vector<std::string> names;
  for (const auto& p : model->parameters()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"kick.delta", "kick.llj3"}));
  auto only_angles = load("slot", xml, "optimizeDurations = false;");
  EXPECT_EQ(only_angles->parameters().size(), 4u);
}

TEST_F(SlotModel, SymmetryMakesTheRightJointFollowTheLeft) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot name="s" delta="0.2"><move id="llj2" angle="10"/><move id="rlj2" angle="-10"/><move id="llj3" angle="5"/><move id="rlj3" angle="5"/></slot>
  </behavior>)", "symmetry = ( { joint = \"rlj2\"; mirrors = \"llj2\"; sign = -1.0; }, { joint = \"rleg3\"; mirrors = \"lleg3\"; sign = 1.0; } );");
  std::vector<std::string> names;
  for (const auto& p : model->parameters()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"s.delta", "s.llj2", "s.llj3"}));
  auto skill = model->build({0.2, 17.0, 21.0});
  skill->start(at(0));
  JointTargets t;
  for (int i = 0; i < 100 && !skill->finished(); ++i) t = skill->execute(at(0.02 * i));
  ASSERT_TRUE(skill->finished());
  EXPECT_NEAR(t.angle_deg[J("rlj2")], -17.0, 1e-12);
  EXPECT_NEAR(t.angle_deg[J("rlj3")], 21.0, 1e-12);
}

TEST_F(SlotModel, XmlRoundTripGivesTheSameSkill) {
  auto model = load("slot", R"(<behavior name="K" type="SlotBehavior">
    <slot name="a" delta="0.3" phaseStart="0" phaseEnd="60"><move id="lleg3" angle="20" kp="2" ki="0.1" kd="0.3"/></slot>
    <slot delta="0.1"><move id="llj3" angle="0"/></slot>
  </behavior>)");
  const ParameterVector changed{0.123456789, 17.25, 0.07, -3.5};
  const std::string xml = model->toXml(changed);
  std::ofstream(dir / "saved.xml") << xml;
  auto reloaded = loadFile("slot", (dir / "saved.xml").string());
  EXPECT_EQ(reloaded->behaviourName(), "K");
  EXPECT_EQ(initialPoint(reloaded->parameters()), changed);
  EXPECT_EQ(reloaded->toXml(changed), xml);
  auto a = model->build(changed), b = reloaded->build(initialPoint(reloaded->parameters()));
  a->start(at(0));
  b->start(at(0));
  for (int i = 0; i < 25; ++i) {
    const auto ta = a->execute(at(0.02 * i)), tb = b->execute(at(0.02 * i));
    EXPECT_EQ(ta.angle_deg, tb.angle_deg);
    EXPECT_EQ(ta.gains[J("llj3")]->kd, tb.gains[J("llj3")]->kd);
  }
}

TEST_F(SlotModel, ReadsFcPortugalJointEntities) {
  auto model = load("slot", "<behavior name=\"K\" type=\"SlotBehavior\"><slot delta=\"0.1\"><move id=\"&lleg2;\" angle=\"-11\"/></slot></behavior>");
  EXPECT_EQ(model->parameters()[1].name, "slot0.llj2");
}
