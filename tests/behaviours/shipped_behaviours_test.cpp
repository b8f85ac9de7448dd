// Every behaviour shipped in behaviors/ loads, runs to its end within its own duration, and
// saves back to the same behaviour. (Whether it stands or kicks is the simulator's test.)
#include "skill_fixture.hpp"

using namespace skillforge;
using namespace skillforge::test;

using ShippedBehaviours = SkillModelTest;

namespace {
std::string modelOf(const std::string& file) {
  const std::string text = readFile(file);
  if (text.find("type=\"SlotBehavior\"") != std::string::npos) return "slot";
  if (text.find("type=\"StepBehavior\"") != std::string::npos) return "step";
  if (text.find("type=\"GaitBehavior\"") != std::string::npos) return "gait";
  return "cpg";
}
}  // namespace

TEST_F(ShippedBehaviours, LoadRunAndRoundTrip) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(kSourceDir) + "/behaviors")) {
    if (entry.path().extension() != ".xml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    auto model = loadFile(modelOf(entry.path().string()), entry.path().string());
    const ParameterVector initial = initialPoint(model->parameters());
    auto skill = model->build(initial);
    skill->start(at(0));
    int cycles = 0;
    while (!skill->finished() && cycles < 1000) skill->execute(at(0.02 * cycles++));
    EXPECT_TRUE(skill->finished());
    std::ofstream(dir / "saved.xml") << model->toXml(initial);
    auto reloaded = loadFile(modelOf(entry.path().string()), (dir / "saved.xml").string());
    EXPECT_EQ(initialPoint(reloaded->parameters()), initial);
  }
  EXPECT_GE(count, 12);  // stand, the kicks, the eight walks of domain II
}

TEST_F(ShippedBehaviours, KicksHaveTheThesisShapeWithFixedResetSlots) {
  auto side = loadFile("slot", std::string(kSourceDir) + "/behaviors/side_kick_left.xml",
                       "slots = [\"shiftWeight\", \"liftLeg\", \"legOut\", \"strike\"];");
  auto forward = loadFile("slot", std::string(kSourceDir) + "/behaviors/forward_kick_right.xml");
  // 6 and 10 slots; the reset slots left out of the side kick's selection.
  for (const auto& p : side->parameters()) {
    EXPECT_NE(p.name.rfind("reset", 0), 0u) << p.name;
  }
  std::set<std::string> forward_slots;
  for (const auto& p : forward->parameters()) forward_slots.insert(p.name.substr(0, p.name.find('.')));
  EXPECT_EQ(forward_slots.size(), 10u);
}
