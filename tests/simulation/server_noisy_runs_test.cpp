// The server's twin (the ode simulator) against the official server's noisy runs of every shipped
// walk and kick (tests/data/server-noisy-runs, noisy_runs.hpp): 24 runs each, beamed a little
// off, their falls and the spread of their endings and of the ball's distance. Without the server; the runs are remade by that folder's
// record.sh when a walk changes.
#include <algorithm>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/plugin_registry.hpp"
#include "experiment/experiment_json.hpp"
#include "run_command.hpp"
#include "tools/noisy_runs.hpp"

namespace skillforge::test {
namespace {

const std::string kNoisyRuns = std::string(kSourceDir) + "/tests/data/server-noisy-runs";

// The recorded noisy runs of these walks and kicks only.
kernel::NoisyRunsSet noisyRunsOf(const std::set<std::string>& names) {
  kernel::NoisyRunsSet set = kernel::readNoisyRuns(kNoisyRuns);
  set.walks.erase(std::remove_if(set.walks.begin(), set.walks.end(), [&](const kernel::NoisyRuns& w) { return !names.count(w.name); }),
                  set.walks.end());
  return set;
}

std::vector<kernel::NoisyRunsFidelity> onTheTwin(const kernel::NoisyRunsSet& set) {
  kernel::PluginRegistry registry({std::filesystem::path(kPluginDir)});
  Value twin = Value::group();
  twin.set("name", Value("ode"));
  return kernel::measureNoisyRuns(set, registry, twin);
}

kernel::Spread spread(int falls, double x, double sd_displacement, double turn, double sd_turn) {
  kernel::Spread s;
  s.runs = 24;
  s.falls = falls;
  s.mean_displacement_m = {x, 0, 0};
  s.sd_displacement_m = sd_displacement;
  s.mean_turn_deg = turn;
  s.sd_turn_deg = sd_turn;
  return s;
}

TEST(NoisyRuns, EveryShippedWalkAndKickHasItsRunsOnTheServer) {
  const kernel::NoisyRunsSet set = kernel::readNoisyRuns(kNoisyRuns);
  EXPECT_DOUBLE_EQ(set.beam_noise_m, 0.01);
  EXPECT_DOUBLE_EQ(set.beam_angle_noise_deg, 2.0);
  std::set<std::string> names;
  for (const auto& w : set.walks) {
    names.insert(w.name);
    EXPECT_EQ(w.server.size(), 24u) << w.name;
  }
  for (const char* kind : {"walk", "kicks"})
    for (const auto& config : std::filesystem::directory_iterator(std::string(kSourceDir) + "/configs/" + kind)) {
      const std::string file = config.path().filename().string();
      if (config.path().extension() != ".cfg" || file.rfind("optimize_", 0) == 0) continue;
      const std::string name = (std::string(kind) == "walk" ? "walk_" : "") + config.path().stem().string();
      EXPECT_TRUE(names.count(name)) << file << " has no noisy runs on the server";
    }
}

TEST(NoisyRuns, SpreadsAgreeWithinWhatTheirRunsCanResolve) {
  const kernel::Spread server = spread(6, -2.4, 0.37, 47, 25);
  EXPECT_TRUE(kernel::spreadMisses(server, server).empty());
  EXPECT_TRUE(kernel::spreadMisses(server, spread(3, -2.4, 0.36, 55, 22)).empty());  // the twin's Back before its re-tune
  EXPECT_EQ(kernel::spreadMisses(server, spread(6, -2.4, 0.37, 67, 25)), std::vector<std::string>{"mean turn off by 20.0 deg"});
  // 18 standing runs of a walk whose turn spreads by 40 deg cannot tell 25 deg apart; 40 deg they can.
  const kernel::Spread wide = spread(6, -2.4, 0.37, 47, 40);
  EXPECT_TRUE(kernel::spreadMisses(wide, spread(6, -2.4, 0.37, 72, 40)).empty());
  EXPECT_EQ(kernel::spreadMisses(wide, spread(6, -2.4, 0.37, 87, 40)), std::vector<std::string>{"mean turn off by 40.0 deg"});
  const auto misses = kernel::spreadMisses(spread(0, 2.2, 0.15, -11, 9), spread(14, 1.3, 0.62, 130, 40));  // the fast mode's Front
  ASSERT_EQ(misses.size(), 5u);
  EXPECT_EQ(misses[0], "falls in 14 of 24 runs against the server's 0 of 24");
  EXPECT_EQ(misses[2], "displacement spread 0.620 m against 0.150 m");
  // A walk that falls in every run is held to its falls alone.
  EXPECT_TRUE(kernel::spreadMisses(spread(24, 0, 0, 0, 0), spread(23, 1, 1, 300, 90)).empty());
  // A kick: the ball's distance over every run, fallen or not (the fast mode's optimized side kick).
  kernel::Spread kick = spread(0, 0, 0.01, 17, 0.7), weak = kick;
  kick.mean_ball_distance_m = 4.69, kick.sd_ball_distance_m = 1.08;
  weak.mean_ball_distance_m = 0.46, weak.sd_ball_distance_m = 0.16;
  EXPECT_TRUE(kernel::spreadMisses(kick, kick).empty());
  EXPECT_EQ(kernel::spreadMisses(kick, weak), (std::vector<std::string>{"mean ball distance 0.460 m against 4.690 m",
                                                                       "ball distance spread 0.160 m against 1.080 m"}));
}

TEST(NoisyRuns, AFolderWithoutItsRunsIsOneLineNamingTheFile) {
  const auto dir = testDir();
  std::filesystem::create_directories(dir / "walk_x");
  std::ofstream(dir / "server_simulator.cfg") << "simulator = { name = \"simspark\"; beamNoise = 0.01; beamAngleNoise = 2.0; };\n";
  std::ofstream(dir / "walk_x" / "run.cfg") << "name = \"x\";\n";
  try {
    kernel::readNoisyRuns(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "walk_x" / "outcomes.json").string() + ": cannot read the server's runs (record.sh writes them)");
  }
  std::ofstream(dir / "server_simulator.cfg") << "simulator = { name = \"simspark\"; };\n";
  try {
    kernel::readNoisyRuns(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "server_simulator.cfg").string() +
                                         ": simulator.beamNoise is missing: the noisy runs need the beam noise they were recorded with");
  }
}

TEST(NoisyRuns, AMissingFolderIsOneLineBeforeAnythingRuns) {
  const auto r = runSkillforge("fidelity --recordings '' --noisy-runs '" + (testDir() / "none").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "skillforge: error: " + (testDir() / "none").string() + ": no such folder of noisy server runs\n");
  EXPECT_EQ(r.out, "");  // not even the captures were replayed
}

TEST(NoisyRuns, TheEndingsArePlottedTheServersBesideTheSimulated) {
  kernel::NoisyRunsFidelity walk;
  walk.name = "walk_x";
  ExperimentOutcome stood, fell;
  stood.agent_displacement_m = {2.0, 0.5, 0};
  fell.fell = true;
  walk.server_runs = {stood, stood};
  walk.simulated_runs = {stood, fell};
  const auto file = testDir() / "endings.svg";
  kernel::writeEndingsPlot(walk, "ode", file);
  std::ifstream in(file);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("walk_x: where the agent ended (2 runs"), std::string::npos);
  EXPECT_NE(svg.find("server: stood"), std::string::npos);
  EXPECT_NE(svg.find("ode: fell"), std::string::npos);
  EXPECT_EQ(svg.find("server: fell"), std::string::npos);  // no series for what did not happen
  EXPECT_THROW(kernel::writeEndingsPlot(walk, "ode", testDir() / "no" / "such" / "dir.svg"), InputError);
  walk.server.mean_ball_distance_m = 4.7;  // a kick: where its ball went
  kernel::writeEndingsPlot(walk, "ode", file);
  std::ifstream kick(file);
  EXPECT_NE(std::string((std::istreambuf_iterator<char>(kick)), std::istreambuf_iterator<char>()).find("where the ball ended"),
            std::string::npos);
}

TEST(NoisyRuns, OnlyANameThatIsNoRecordingIsOneLineWithTheNearest) {
  const std::string data = std::string(kSourceDir) + "/tests/data/";
  const auto r = runSkillforge("fidelity --recordings '" + data + "server-recordings' --noisy-runs '" + data +
                               "server-noisy-runs' --only walk_Bak");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "skillforge: error: --only walk_Bak: no recording or noisy runs of that name (did you mean walk_Back?)\n");
  EXPECT_EQ(r.out, "");
}

// The walks run on every core at once: each must come out as it does alone.
TEST(NoisyRuns, MeasuredTogetherEachComesOutAsAlone) {
#ifndef SKILLFORGE_HAVE_ODE_PLUGIN
  GTEST_SKIP() << "the ode simulator is not built (apt install libode-dev)";
#endif
  const kernel::NoisyRunsSet both = noisyRunsOf({"forward_kick_right", "side_kick_left"});
  ASSERT_EQ(both.walks.size(), 2u);
  const auto together = onTheTwin(both);
  for (std::size_t i = 0; i < 2; ++i) {
    kernel::NoisyRunsSet one = both;
    one.walks = {both.walks[i]};
    const auto alone = onTheTwin(one);
    ASSERT_EQ(alone[0].simulated_runs.size(), together[i].simulated_runs.size());
    for (std::size_t k = 0; k < alone[0].simulated_runs.size(); ++k)
      EXPECT_EQ(kernel::toJson(alone[0].simulated_runs[k]), kernel::toJson(together[i].simulated_runs[k])) << both.walks[i].name << " run " << k;
  }
}

class TheTwinOnNoisyRuns : public testing::TestWithParam<std::string> {};

// Each walk and kick its own test: 24 runs of 20 cycles take a few seconds on the twin.
TEST_P(TheTwinOnNoisyRuns, FallsAndEndingsSpreadAsTheServers) {
#ifndef SKILLFORGE_HAVE_ODE_PLUGIN
  GTEST_SKIP() << "the ode simulator is not built (apt install libode-dev)";
#endif
  const kernel::NoisyRunsSet set = noisyRunsOf({GetParam()});
  ASSERT_EQ(set.walks.size(), 1u);
  const auto results = onTheTwin(set);
  ASSERT_EQ(results.size(), 1u);
  std::string misses;
  for (const auto& m : results[0].misses) misses += m + "; ";
  EXPECT_TRUE(results[0].misses.empty()) << GetParam() << ": " << misses;
  EXPECT_EQ(results[0].simulated.runs, 24);
}

INSTANTIATE_TEST_SUITE_P(Walks, TheTwinOnNoisyRuns,
                         testing::Values("walk_Back", "walk_Front", "walk_FrontF", "walk_FrontS", "walk_RotLeft",
                                         "walk_RotLeftS", "walk_RotRight", "walk_RotRightS", "walk_SideWalkLeft",
                                         "walk_SideWalkRight", "distance_kick_4m_optimized", "forward_kick_right",
                                         "forward_kick_right_max", "forward_kick_right_optimized", "side_kick_left",
                                         "side_kick_left_optimized"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace skillforge::test
