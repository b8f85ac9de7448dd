#include "skill_fixture.hpp"

using namespace skillforge;
using namespace skillforge::test;

using StepModel = SkillModelTest;
using CpgModel = SkillModelTest;

namespace {
const std::string kSteps = R"(<behavior name="Squat" type="StepBehavior">
  <step name="down" timeout="1.0" tolerance="2.0"><move id="llj4" angle="-40"/><move id="rlj4" angle="-40" tolerance="5"/></step>
  <step name="up" timeout="0.5"><move id="llj4" angle="0"/></step>
</behavior>)";
}  // namespace

// Eq. 2.1: a step's targets are given at once; the step ends when every joint is within its
// tolerance (or on timeout).
TEST_F(StepModel, AStepEndsWhenEveryJointIsWithinTolerance) {
  auto model = load("step", kSteps);
  auto skill = model->build(initialPoint(model->parameters()));
  JointAngles q{};
  skill->start(at(0, q));
  auto t = skill->execute(at(0, q));
  EXPECT_DOUBLE_EQ(t.angle_deg[J("llj4")], -40);  // the whole step at once
  EXPECT_DOUBLE_EQ(t.angle_deg[J("rlj4")], -40);
  q[J("llj4")] = -38.5;  // within 2
  q[J("rlj4")] = -34.0;  // not within 5
  EXPECT_DOUBLE_EQ(skill->execute(at(0.1, q)).angle_deg[J("llj4")], -40);  // still step "down"
  q[J("rlj4")] = -35.5;  // within its own tolerance of 5
  t = skill->execute(at(0.12, q));
  EXPECT_DOUBLE_EQ(t.angle_deg[J("llj4")], 0);    // step "up"
  EXPECT_DOUBLE_EQ(t.angle_deg[J("rlj4")], -40);  // held at its last target
  EXPECT_FALSE(skill->finished());
  q[J("llj4")] = -1.0;
  skill->execute(at(0.14, q));
  EXPECT_TRUE(skill->finished());
}

TEST_F(StepModel, AStepThatIsNeverReachedTimesOut) {
  auto model = load("step", kSteps);
  auto skill = model->build(initialPoint(model->parameters()));
  const JointAngles stuck{};
  skill->start(at(5, stuck));
  EXPECT_DOUBLE_EQ(skill->execute(at(5.98, stuck)).angle_deg[J("llj4")], -40);
  EXPECT_DOUBLE_EQ(skill->execute(at(6.0, stuck)).angle_deg[J("llj4")], 0);  // 1.0 s timeout
  skill->execute(at(6.5, stuck));
  EXPECT_TRUE(skill->finished());
}

TEST_F(StepModel, ParametersAndRoundTrip) {
  auto model = load("step", kSteps);
  std::vector<std::string> names;
  for (const auto& p : model->parameters()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"down.timeout", "down.llj4", "down.rlj4", "up.timeout", "up.llj4"}));
  const ParameterVector v{0.75, -55, -45, 0.3, -2};
  std::ofstream(dir / "saved.xml") << model->toXml(v);
  auto reloaded = loadFile("step", (dir / "saved.xml").string());
  EXPECT_EQ(initialPoint(reloaded->parameters()), v);
  EXPECT_EQ(reloaded->toXml(v), model->toXml(v));
}

namespace {
const std::string kWalk = R"(<behavior name="Walk" type="CPGBehavior" period="1.0" cycles="2">
  <pattern id="llj3" offset="10" amplitude="5" phase="0"/>
  <pattern id="rlj3" offset="10" amplitude="5" phase="0"/>
  <pattern id="laj1" offset="-90" amplitude="10" phase="0"/>
</behavior>)";
}  // namespace

// angle = offset + amplitude sin(2 pi t / T + phase + leg phase), leg phase -90 (left leg),
// +90 (right leg), 0 (arms). At t = 0.5, T = 1: left 10 + 5 sin(pi - pi/2) = 15,
// right 10 + 5 sin(pi + pi/2) = 5; at t = 0.25 the arm is -90 + 10 sin(pi/2) = -80.
TEST_F(CpgModel, PatternsFollowTheGaitWithTheLegsInAntiphase) {
  auto model = load("cpg", kWalk);
  auto skill = model->build(initialPoint(model->parameters()));
  skill->start(at(2.0));
  const auto quarter = skill->execute(at(2.23));
  EXPECT_NEAR(quarter.angle_deg[J("laj1")], -80, 1e-9);
  EXPECT_NEAR(quarter.angle_deg[J("llj3")], 10, 1e-9);
  const auto half = skill->execute(at(2.48));
  EXPECT_NEAR(half.angle_deg[J("llj3")], 15, 1e-9);
  EXPECT_NEAR(half.angle_deg[J("rlj3")], 5, 1e-9);
  EXPECT_FALSE(half.active[J("llj4")]);
}

TEST_F(CpgModel, RunsItsCyclesAndStopsAtTheEndOfAGaitCycle) {
  auto model = load("cpg", kWalk);
  {
    auto skill = model->build(initialPoint(model->parameters()));
    skill->start(at(0));
    int cycles = 0;
    while (!skill->finished() && cycles < 1000) skill->execute(at(0.02 * cycles++));
    EXPECT_EQ(cycles, 100);  // 2 gait cycles of 1 s
  }
  {
    auto skill = model->build(initialPoint(model->parameters()));
    skill->start(at(0));
    int cycles = 0;
    while (!skill->finished() && cycles < 1000) {
      skill->execute(at(0.02 * cycles++));
      if (cycles == 10) skill->stop();  // at 0.2 s: the first gait cycle still ends at 1.0 s
    }
    EXPECT_EQ(cycles, 50);
  }
}

TEST_F(CpgModel, ParametersSymmetryAndRoundTrip) {
  auto model = load("cpg", kWalk, "symmetry = ( { joint = \"rlj3\"; mirrors = \"llj3\"; sign = 1.0; } );");
  std::vector<std::string> names;
  for (const auto& p : model->parameters()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gait.period", "llj3.offset", "llj3.amplitude", "llj3.phase",
                                             "laj1.offset", "laj1.amplitude", "laj1.phase"}));
  const ParameterVector v{0.8, 12, 7, 15, -85, 9, 0};
  const std::string xml = model->toXml(v);
  EXPECT_NE(xml.find("<pattern id=\"rlj3\" offset=\"12\" amplitude=\"7\" phase=\"15\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("period=\"0.8\" cycles=\"2\""), std::string::npos) << xml;
  std::ofstream(dir / "saved.xml") << xml;
  auto reloaded = loadFile("cpg", (dir / "saved.xml").string());
  EXPECT_EQ(reloaded->toXml(initialPoint(reloaded->parameters())), xml);
}
