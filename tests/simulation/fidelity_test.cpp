// The Simbody NAO against the official server's recordings (tests/data/simspark-captures, from
// rcssserver3d 0.7.3): what already matches, asserted; the rest is in docs/fidelity.md.
#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"
#include "simbody_fixture.hpp"
#include "tools/fidelity.hpp"

namespace skillforge::test {
namespace {

// The simbody simulator with the server's latency unless `simulator` says otherwise.
kernel::FidelityReport fidelityOf(Value simulator) {
  if (!simulator.find("name")) simulator.set("name", Value("simbody"));
  if (!simulator.find("latency")) simulator.set("latency", Value(1));
  kernel::PluginRegistry registry({std::filesystem::path(kPluginDir)});
  const kernel::SelectedPlugin selected = kernel::selectPlugin(registry, PluginKind::Simulator, simulator);
  const auto sim = kernel::makeSimulator(*selected.plugin, SimulatorContext{selected.settings, 1, {}});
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

// In the leg swing the server's robot leans, its uncommanded left hip gives way, and it stays
// up. Ours must not tip over: a motor at its torque limit that pushed its joint on past the
// commanded speed (the solver's old active set) whipped the hips round and felled it.
TEST(Fidelity, TheSwingingRobotLeansAndStaysUpAsOnTheServer) {
  const kernel::FidelityReport r = fidelityOf(Value::group());
  EXPECT_LT(r.torso_height.rms, 0.02);
  EXPECT_LT(r.gyro_x.rms, 40.0);  // the recorded pitch rate peaks at 130 deg/s
  for (const auto& joint : r.joints)
    if (joint.name.back() == '3') EXPECT_LE(joint.rms, 10.0) << joint.name;  // hips: docs/fidelity.md
}

// With the server's own contact (configs/simulation/simspark_contact.cfg: friction without a
// Coulomb limit, ODE's force-dependent slip, a fitted softness) the hips follow the recording.
TEST(Fidelity, WithTheServersContactTheSwingingHipsFollowTheRecordingWithinTwoDegrees) {
  const Settings config = kernel::readConfigFile(std::string(kSourceDir) + "/configs/simulation/simspark_contact.cfg");
  const kernel::FidelityReport r = fidelityOf(config.at("simulator"));
  EXPECT_NEAR(r.stand_force_simulated_n, r.stand_force_recorded_n, 0.02 * r.stand_force_recorded_n);
  EXPECT_NEAR(r.stand_height_simulated_m, r.stand_height_recorded_m, 0.01);
  ASSERT_EQ(r.joints.size(), 6u);  // both hips, knees and ankles move
  for (const auto& joint : r.joints) EXPECT_LE(joint.rms, 2.0) << joint.name;
  EXPECT_LT(r.torso_height.rms, 0.01);
  EXPECT_LT(r.gyro_x.rms, 15.0);
  EXPECT_NEAR(r.ball_stop_simulated_m, r.ball_stop_recorded_m, 0.10 * r.ball_stop_recorded_m);
}

}  // namespace
}  // namespace skillforge::test
