// The Simbody NAO against the official server's recordings (tests/data/simspark-captures, from
// rcssserver3d 0.7.3): what already matches, asserted; the rest is in docs/fidelity.md.
#include "fidelity.hpp"
#include "plugin_objects.hpp"
#include "plugin_selection.hpp"
#include "simbody_fixture.hpp"

namespace skillforge::test {
namespace {

TEST(Fidelity, StandingKneesAnklesAndTheBallMatchTheOfficialServer) {
  kernel::PluginRegistry registry({std::filesystem::path(kPluginDir)});
  Value group = Value::group();
  group.set("name", Value("simbody"));
  const kernel::SelectedPlugin selected = kernel::selectPlugin(registry, PluginKind::Simulator, group);
  const auto sim = kernel::makeSimulator(*selected.plugin, SimulatorContext{selected.settings, 1});
  const kernel::FidelityReport r =
      kernel::measureFidelity(*sim, std::string(kSourceDir) + "/tests/data/simspark-captures");

  EXPECT_NEAR(r.stand_force_simulated_n, r.stand_force_recorded_n, 0.02 * r.stand_force_recorded_n);
  EXPECT_NEAR(r.stand_height_simulated_m, r.stand_height_recorded_m, 0.01);
  for (const auto& joint : r.joints)
    if (joint.name.back() == '4' || joint.name.back() == '5')  // knees and ankles of the squat
      EXPECT_LE(joint.rms, 2.0) << joint.name;
  EXPECT_NEAR(r.ball_stop_simulated_m, r.ball_stop_recorded_m, 0.10 * r.ball_stop_recorded_m);
}

}  // namespace
}  // namespace skillforge::test
