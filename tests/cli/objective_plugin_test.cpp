// Objectives from plugins: `objective = "name"` or `{ name = ...; settings }` in a behaviour
// optimization, scored by a shared object (here plugins/objectives/kick_to_point), with its
// settings checked and its mistakes (a NaN score) named.
#include <cmath>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

std::string sideKick(const std::string& objective, const std::string& extra = "") {
  const std::string src = kSourceDir;
  return "name = \"side\";\nseed = 4;\nbehavior = \"" + src + "/behaviors/side_kick_left.xml\";\n"
         "slots = [\"legOut\", \"strike\"];\n" + objective + "\nalgorithm = \"hcr\";\nnumExp = 1;\nnMax = 4;\n"
         "useGyroStabilization = true;\nwaitAfter = 3.0;\nbeamBall = [0.03, 0.16];\n"
         "experiment = { prepare = \"" + src + "/behaviors/stand.xml\"; };\n" + extra;
}

TEST(ObjectivePlugin, ScoresEveryExperimentWithItsSettings) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "side.cfg", sideKick("objective = { name = \"kick_to_point\"; x = 0.0; y = 2.0; };"));
  const auto r = runSkillforge("optimize " + config + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  const auto& data = summary["best"]["data"];
  const double dx = data["ball_displacement_x_m"].get<double>(), dy = data["ball_displacement_y_m"].get<double>();
  const double fell = data["fell"].get<double>();
  // One experiment per candidate (no noise): the fitness is the plugin's formula on its data.
  EXPECT_NEAR(summary["best"]["fitness"].get<double>(), -std::hypot(dx - 0.0, dy - 2.0) - 5.0 * fell, 1e-9);
  EXPECT_GT(dy, 0.5);  // it still kicks to the left
}

TEST(ObjectivePlugin, ANameAloneTakesTheDefaults) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "side.cfg", sideKick("objective = \"kick_to_point\";"));
  const auto r = runSkillforge("optimize " + config + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  const auto& data = summary["best"]["data"];
  EXPECT_NEAR(summary["best"]["fitness"].get<double>(),
              -std::hypot(data["ball_displacement_x_m"].get<double>() - 4.0, data["ball_displacement_y_m"].get<double>()) -
                  5.0 * data["fell"].get<double>(), 1e-9);
}

TEST(ObjectivePlugin, BadNamesAndSettingsAreOneLineErrors) {
  const auto dir = testDir();
  expectOneLineError(runSkillforge("check " + writeConfig(dir, "a.cfg", sideKick("objective = \"kick_to_pont\";"))), 2,
                     {"a.cfg:5", "unknown objective 'kick_to_pont'", "did you mean 'kick_to_point'", "side_kick"});
  expectOneLineError(runSkillforge("check " + writeConfig(dir, "b.cfg", sideKick("objective = { name = \"kick_to_point\"; z = 1.0; };"))),
                     2, {"b.cfg:5", "'objective.z'", "kick_to_point"});
  // The thesis's name is its plugin's, side_kick, which takes no settings.
  expectOneLineError(runSkillforge("check " + writeConfig(dir, "c.cfg", sideKick("objective = { name = \"sideKick\"; x = 1.0; };"))),
                     2, {"c.cfg:5", "'objective.x'", "side_kick"});
}

TEST(ObjectivePlugin, ANonFiniteScoreStopsTheRunNamingThePluginAndKeepsTheLog) {
  const auto dir = testDir();
  const std::string plugin = std::string(kFixturePluginDir) + "/skillforge_objective_nan_objective.so";
  const auto config = writeConfig(dir, "side.cfg", sideKick("objective = \"nan_objective\";", "plugins = [\"" + plugin + "\"];\n"));
  const auto r = runSkillforge("optimize " + config + " --out " + (dir / "run").string());
  expectOneLineError(r, 2, {"nan_objective", "score() returned nan", "finite number"});
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "log.csv"));
}

}  // namespace
}  // namespace skillforge::test
