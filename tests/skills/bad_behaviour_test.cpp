// Bad behaviour files and selections: InputError naming file:line and what to do.
#include "skill_fixture.hpp"

using namespace skillforge::test;

using BadBehaviour = SkillModelTest;

namespace {
std::string slots(const std::string& body) { return "<behavior name=\"K\" type=\"SlotBehavior\">\n" + body + "\n</behavior>"; }
const std::string kGood = "<slot name=\"a\" delta=\"0.1\"><move id=\"llj3\" angle=\"20\"/></slot>";
}  // namespace

TEST_F(BadBehaviour, MalformedXmlGivesFileAndLine) {
  const std::string e = errorOf("slot", slots("<slot delta=\"0.1\">\n<move id=\"llj3\" angle=\"20\">\n</slot>"));
  EXPECT_NE(e.find("b.xml:"), std::string::npos) << e;
  EXPECT_NE(e.find(": malformed XML"), std::string::npos) << e;
}

TEST_F(BadBehaviour, MissingFile) {
  try {
    loadFile("slot", (dir / "none.xml").string());
    FAIL();
  } catch (const skillforge::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.xml: cannot read the behaviour file"), std::string::npos) << e.what();
  }
}

TEST_F(BadBehaviour, UnknownJointListsTheValidOnes) {
  const std::string e = errorOf("slot", slots("<slot delta=\"0.1\">\n<move id=\"lleg9\" angle=\"20\"/></slot>"));
  EXPECT_NE(e.find("b.xml:3: unknown joint 'lleg9'; valid joints: hj1 (head1), hj2 (head2)"), std::string::npos) << e;
  EXPECT_NE(e.find("rlj6 (rleg6)"), std::string::npos);
}

TEST_F(BadBehaviour, AngleOutsideTheJointLimitsIsAnError) {
  const std::string e = errorOf("slot", slots("<slot delta=\"0.1\"><move id=\"llj4\" angle=\"30\"/></slot>"));
  EXPECT_NE(e.find("b.xml:2: angle=\"30\" for llj4 (lleg4, left knee) is outside its limits [-130, 1] degrees"), std::string::npos) << e;
}

TEST_F(BadBehaviour, NegativeOrZeroDurations) {
  EXPECT_NE(errorOf("slot", slots("<slot delta=\"0\"/>")).find("delta=\"0\" of <slot> must be a positive number of seconds"),
            std::string::npos);
  EXPECT_NE(errorOf("slot", slots("<slot delta=\"-0.2\"/>")).find("delta=\"-0.2\""), std::string::npos);
  EXPECT_NE(errorOf("slot", slots("<slot/>")).find("<slot> needs delta=\"...\""), std::string::npos);
  EXPECT_NE(errorOf("slot", slots("<slot delta=\"1e308\"/>")).find("of <slot> is more than an hour"), std::string::npos);
  EXPECT_NE(errorOf("step", "<behavior name=\"S\" type=\"StepBehavior\"><step timeout=\"-1\"/></behavior>").find("timeout=\"-1\""),
            std::string::npos);
  EXPECT_NE(errorOf("cpg", "<behavior name=\"C\" type=\"CPGBehavior\" period=\"0\" cycles=\"1\"/>").find("period=\"0\""),
            std::string::npos);
}

TEST_F(BadBehaviour, AGaitWithAnUnknownAttributeOrAValueOutOfReach) {
  const auto gait = [](const std::string& attributes) {
    return "<behavior name=\"G\" type=\"GaitBehavior\" cycles=\"1\">\n<gait " + attributes + "/></behavior>";
  };
  EXPECT_NE(errorOf("gait", gait("stepLength=\"2\"")).find(":2: <gait> has no attribute 'stepLength' (it has: stepTime, stepX"),
            std::string::npos);
  EXPECT_NE(errorOf("gait", gait("hipHeight=\"25\"")).find("hipHeight = 25 is outside [14, 21.5] (cm, ankles below the hips)"),
            std::string::npos);
  EXPECT_NE(errorOf("gait", "<behavior name=\"G\" type=\"GaitBehavior\"/>").find("needs a <gait .../> element"),
            std::string::npos);
  EXPECT_NE(errorOf("gait", "<behavior name=\"G\" type=\"GaitBehavior\" cycles=\"1.5\"><gait/></behavior>")
                .find("cycles must be a whole number"),
            std::string::npos);
}

// An attribute no model reads is a typo, named with the file, the line and the ones it has.
TEST_F(BadBehaviour, AnUnknownAttributeIsNamed) {
  EXPECT_NE(errorOf("slot", slots("<slot delta=\"0.1\">\n<move id=\"llj3\" angle=\"20\" kpp=\"3\"/></slot>"))
                .find("b.xml:3: <move> has no attribute 'kpp' (it has: id, angle, kp, ki, kd)"),
            std::string::npos);
  EXPECT_NE(errorOf("slot", slots("<slot dleta=\"0.1\"/>")).find("<slot> has no attribute 'dleta'"), std::string::npos);
  EXPECT_NE(errorOf("step", "<behavior name=\"S\" type=\"StepBehavior\"><step timeuot=\"1\"/></behavior>")
                .find("<step> has no attribute 'timeuot' (it has: name, timeout, tolerance)"),
            std::string::npos);
  EXPECT_NE(errorOf("cpg", "<behavior name=\"C\" type=\"CPGBehavior\" period=\"1\" cycles=\"1\">"
                           "<pattern id=\"llj3\" amplitude=\"5\" phse=\"3\"/></behavior>")
                .find("<pattern> has no attribute 'phse'"),
            std::string::npos);
  EXPECT_NE(errorOf("gait", "<behavior name=\"G\" type=\"GaitBehavior\" cycels=\"2\"><gait/></behavior>")
                .find("<behavior> has no attribute 'cycels' (it has: name, type, cycles)"),
            std::string::npos);
}

TEST_F(BadBehaviour, AnotherOrUnknownBehaviourType) {
  EXPECT_NE(errorOf("slot", "<behavior name=\"K\" type=\"StepBehavior\"/>")
                .find("behaviour type 'StepBehavior', but this model reads 'SlotBehavior' (known types: StepBehavior, SlotBehavior, CPGBehavior, GaitBehavior)"),
            std::string::npos);
  EXPECT_NE(errorOf("slot", "<behavior name=\"K\" type=\"WalkBehavior\"/>").find("behaviour type 'WalkBehavior'"), std::string::npos);
  EXPECT_NE(errorOf("slot", "<kick name=\"K\"/>").find("the root element must be <behavior"), std::string::npos);
}

TEST_F(BadBehaviour, AJointTwiceInOneSlotOrAnUnknownElement) {
  EXPECT_NE(errorOf("slot", slots("<slot delta=\"0.1\"><move id=\"llj3\" angle=\"1\"/><move id=\"lleg3\" angle=\"2\"/></slot>"))
                .find("joint 'lleg3' moves twice in slot 'slot0'"),
            std::string::npos);
  EXPECT_NE(errorOf("slot", slots("<step delta=\"0.1\"/>")).find("unexpected <step> in <behavior>; expected <slot>"), std::string::npos);
}

TEST_F(BadBehaviour, SelectionNamingASlotThatDoesNotExist) {
  const std::string e = errorOf("slot", slots(kGood), "slots = [\"kick\"];");
  EXPECT_NE(e.find("selection.cfg:1: 'slots[0]' names 'kick', which"), std::string::npos) << e;
  EXPECT_NE(e.find("does not have (it has: a)"), std::string::npos) << e;
}

TEST_F(BadBehaviour, SelectionNamingAJointThatDoesNotExistOrNeverMoves) {
  EXPECT_NE(errorOf("slot", slots(kGood), "joints = [\"knee\"];").find("names unknown joint 'knee'; valid joints:"), std::string::npos);
  EXPECT_NE(errorOf("slot", slots(kGood), "joints = [\"rlj4\"];").find("names joint 'rlj4', which"), std::string::npos);
  EXPECT_NE(errorOf("slot", slots(kGood), "fixed = [\"a.rlj4\"];").find("'fixed[0]' names 'a.rlj4', which is no value"),
            std::string::npos);
}

TEST_F(BadBehaviour, ASymmetryThatPairsNothing) {
  const std::string e = errorOf("slot", slots(kGood), "symmetry = ( { joint = \"rlj3\"; mirrors = \"llj3\"; } );");
  EXPECT_NE(e.find("the symmetry rlj3 = -1.000000 * llj3 pairs nothing"), std::string::npos) << e;
  EXPECT_NE(errorOf("slot", slots(kGood), "symmetry = ( { joint = \"rlj3\"; mirror = \"llj3\"; } );").find("unknown setting"),
            std::string::npos);
  EXPECT_NE(errorOf("slot", slots(kGood), "symmetry = ( { joint = \"rlj3\"; mirrors = \"llj3\"; sgn = 1; } );")
                .find("did you mean 'sign'?"),
            std::string::npos);
  EXPECT_NE(errorOf("slot", slots(kGood), "symmetry = ( { joint = \"rlj3\"; mirror = \"llj3\"; } );").find("did you mean 'mirrors'?"),
            std::string::npos);
}

TEST_F(BadBehaviour, UnknownSelectionSetting) {
  const std::string e = errorOf("slot", slots(kGood), "slot = [\"a\"];");
  EXPECT_NE(e.find("unknown setting 'slot' for skill 'slot'; did you mean 'slots'?"), std::string::npos) << e;
}
