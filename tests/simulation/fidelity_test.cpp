// The Simbody NAO against the official server's recordings (tests/data/simspark-captures, from
// rcssserver3d 0.7.3): what already matches, asserted; the rest is in docs/fidelity.md.
#include "fidelity.hpp"
#include "plugin_objects.hpp"
#include "plugin_selection.hpp"
#include "simbody_fixture.hpp"

namespace skillforge::test {
namespace {

kernel::FidelityReport fidelityOf(Value simulator) {
  kernel::PluginRegistry registry({std::filesystem::path(kPluginDir)});
  simulator.set("name", Value("simbody"));
  const kernel::SelectedPlugin selected = kernel::selectPlugin(registry, PluginKind::Simulator, simulator);
  const auto sim = kernel::makeSimulator(*selected.plugin, SimulatorContext{selected.settings, 1});
  return kernel::measureFidelity(*sim, std::string(kSourceDir) + "/tests/data/simspark-captures");
}

TEST(Fidelity, StandingKneesAnklesAndTheBallMatchTheOfficialServer) {
  const kernel::FidelityReport r = fidelityOf(Value::group());

  EXPECT_NEAR(r.stand_force_simulated_n, r.stand_force_recorded_n, 0.02 * r.stand_force_recorded_n);
  EXPECT_NEAR(r.stand_height_simulated_m, r.stand_height_recorded_m, 0.01);
  for (const auto& joint : r.joints)
    if (joint.name.back() == '4' || joint.name.back() == '5')  // knees and ankles of the squat
      EXPECT_LE(joint.rms, 2.0) << joint.name;
  EXPECT_NEAR(r.ball_stop_simulated_m, r.ball_stop_recorded_m, 0.10 * r.ball_stop_recorded_m);
}

// A compliant motor (motorGain, opt-in) gives way under load as the server's does: the robot of
// the leg-swing capture then leans and stays up, as it does on the server, where the exact
// motor tips it over.
TEST(Fidelity, ACompliantMotorKeepsTheSwingingRobotUpAsTheServerDoes) {
  const kernel::FidelityReport exact = fidelityOf(Value::group());
  Value compliant = Value::group();
  compliant.set("motorGain", Value(30.0));
  const kernel::FidelityReport soft = fidelityOf(compliant);
  EXPECT_GT(exact.torso_height.rms, 0.1);  // the exact motor's robot falls
  EXPECT_LT(soft.torso_height.rms, 0.02);
  EXPECT_LT(soft.gyro_x.rms, 0.5 * exact.gyro_x.rms);
  EXPECT_NEAR(soft.stand_force_simulated_n, soft.stand_force_recorded_n, 0.02 * soft.stand_force_recorded_n);
  EXPECT_NEAR(soft.stand_height_simulated_m, soft.stand_height_recorded_m, 0.01);
}

}  // namespace
}  // namespace skillforge::test
