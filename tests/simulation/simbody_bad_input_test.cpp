// Bad simulator input ends in a one-line error naming the file and line, or, at run time, in a
// failed experiment with its reason; never in a crash.
#include <cmath>
#include <limits>

#include "cli_expect.hpp"
#include "simbody_fixture.hpp"

namespace skillforge::test {
namespace {

TEST(SimbodyBadInput, AnIntegratorStepThatDoesNotDivideTheCycleNamesTheLine) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "bad_step.cfg",
                                experimentConfig("stand.xml", "", "mode = \"compliant\";\n compliantStep = 0.0007;"));
  const auto r = runSkillforge("run '" + file + "'");
  expectOneLineError(r, 2, {file + ":2: 'compliantStep' = 0.000700 does not divide the 0.02 s agent cycle"});
}

TEST(SimbodyBadInput, AnIntegratorStepOutOfRangeNamesTheLine) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "big_step.cfg", experimentConfig("stand.xml", "", "mode = \"compliant\";\n compliantStep = 0.01;"));
  const auto r = runSkillforge("run '" + file + "'");
  expectOneLineError(r, 2, {file + ":2:"});
}

TEST(SimbodyBadInput, AnUnknownModeNamesTheLine) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "mode.cfg", experimentConfig("stand.xml", "", "mode = \"quick\";"));
  const auto r = runSkillforge("run '" + file + "'");
  expectOneLineError(r, 2, {"'mode' must be \"fast\" or \"compliant\", not \"quick\""});
}

TEST(SimbodyBadInput, ABeamOutsideTheFieldNamesTheLine) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "beam.cfg", experimentConfig("stand.xml", "\n beamAgent = [20.0, 0.0, 0.0];"));
  const auto r = runSkillforge("run '" + file + "'");
  expectOneLineError(r, 2, {file + ":4: 'experiment.beamAgent' = (20.000000, 0.000000) is outside the 30 x 20 m field"});
}

TEST(SimbodyBadInput, ABeamOutsideTheFieldAtRunTimeFailsTheCallClearly) {
  Experiments e;
  const auto sim = e.load(experimentConfig("stand.xml", "waitAfter = 0.0;")).makeSimulator(1);
  try {
    sim->beamAgent(0, 11, 0);
    FAIL() << "no error";
  } catch (const RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("outside the 30 x 20 m field"), std::string::npos) << error.what();
  }
}

TEST(SimbodyBadInput, ANonFiniteCommandFailsTheExperimentNotTheProcess) {
  Experiments e;
  const auto sim = e.load(experimentConfig("stand.xml", "waitAfter = 0.0;")).makeSimulator(1);
  JointVelocities command{};
  command[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    sim->step(command);
    FAIL() << "no error";
  } catch (const RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("joint laj2 is not a number"), std::string::npos) << error.what();
  }
  sim->reset(1);  // the instance is still usable
  EXPECT_NO_THROW(sim->step(JointVelocities{}));
}

TEST(SimbodyBadInput, AnExplodingSimulationEndsTheExperimentAsFailedWithAReason) {
  // A ball thrown at 10 km/s: the world cannot stay sane, and the experiment says so.
  Experiments e;
  const auto sim = e.load(experimentConfig("stand.xml", "waitAfter = 0.0;")).makeSimulator(1);
  sim->reset(1);
  sim->placeBall({0.3, 0, 0.3}, {-10000, 0, 0});
  try {
    for (int k = 0; k < 50; ++k) sim->step(JointVelocities{});
    FAIL() << "no error";
  } catch (const RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("diverged"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace skillforge::test
