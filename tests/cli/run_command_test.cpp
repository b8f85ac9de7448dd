// `skillforge run`, as a user calls it on the shipped configs.
#include <regex>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

std::string shippedConfig(const std::string& name) { return std::string(kSourceDir) + "/configs/" + name; }

TEST(RunCommand, PrintsEveryExperimentsDataAsJson) {
  const auto r = runSkillforge("run '" + shippedConfig("kicks/side_kick_left.cfg") + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto all = nlohmann::json::parse(r.out);
  ASSERT_EQ(all.size(), 1u);
  const auto& d = all[0];
  EXPECT_TRUE(d["failure"].is_null());
  for (const char* key : {"behaviour_duration_s", "stabilization_time_s", "agent_initial_orientation_deg",
                          "agent_final_orientation_deg", "simulation_time_s"})
    EXPECT_TRUE(d[key].is_number()) << key;
  EXPECT_TRUE(d["fell"].is_boolean());
  for (const char* key : {"agent_initial_position_m", "agent_final_position_m", "agent_displacement_m",
                          "ball_initial_position_m", "ball_final_position_m", "ball_displacement_m"})
    for (const char* axis : {"x", "y", "z"}) EXPECT_TRUE(d[key][axis].is_number()) << key << '.' << axis;
  EXPECT_GT(d["ball_displacement_m"]["y"].get<double>(), 1.0);
}

TEST(RunCommand, ASeedOverrideRepeatsARunExactly) {
  const std::string args = "run '" + shippedConfig("kicks/forward_kick_right.cfg") + "' --json --seed 5";
  const auto a = runSkillforge(args), b = runSkillforge(args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(RunCommand, WritesTheTraceAndThePicture) {
  const auto dir = testDir();
  const auto r = runSkillforge("run '" + shippedConfig("simulation/stand.cfg") + "' --trace '" +
                               (dir / "trace.csv").string() + "' --plot '" + (dir / "paths.svg").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string trace = readFile(dir / "trace.csv");
  EXPECT_EQ(trace.rfind("time_s,torso_x_m", 0), 0u);
  EXPECT_GT(std::count(trace.begin(), trace.end(), '\n'), 500);  // 10 s of 20 ms cycles
  const std::string svg = readFile(dir / "paths.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("torso"), std::string::npos);
}

// Validating a behaviour: numExp experiments end with what they measured together.
TEST(RunCommand, SeveralExperimentsEndWithTheirSummary) {
  const auto dir = testDir();
  const auto noisy = writeConfig(dir, "noisy.cfg", "simulator = { name = \"simbody\"; beamNoise = 0.005; };\n");
  const auto config = writeConfig(dir, "kick3.cfg",
                                  "@include \"" + shippedConfig("kicks/side_kick_left.cfg") + "\"\n");
  const auto r = runSkillforge("run " + config + " --simulator " + noisy + " --seed 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("over "), std::string::npos) << "one experiment needs no summary";
  // --experiments N replaces the config's numExp (a validation run on the server: 20 with noise).
  const auto r3 = runSkillforge("run " + config + " --simulator " + noisy + " --experiments 3");
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r3.out, m, std::regex("over 3 experiments: fell in (\\d+), ball ([0-9.]+) m on average "
                                                      "\\(([0-9.]+) to ([0-9.]+)\\)")))
      << r3.out;
  EXPECT_LE(std::stod(m[3]), std::stod(m[2]));
  EXPECT_LE(std::stod(m[2]), std::stod(m[4]));
  EXPECT_GT(std::stod(m[3]), 0.5) << "the hand-made side kick kicks every time";
  const auto none = runSkillforge("run " + config + " --experiments 0");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.err.find("--experiments 0: give at least 1"), std::string::npos) << none.err;
}

// --simulator FILE: FILE's simulator group takes the place of the config's, checked as any.
TEST(RunCommand, TheSimulatorOptionReplacesTheConfigsSimulator) {
  const auto dir = testDir();
  const std::string config = shippedConfig("kicks/side_kick_left.cfg");
  const auto noisy = writeConfig(dir, "noisy.cfg", "simulator = { name = \"simbody\"; beamNoise = 0.05; };\n");
  const auto plain = runSkillforge("run '" + config + "' --json");
  const auto replaced = runSkillforge("run '" + config + "' --json --simulator " + noisy);
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  const auto a = nlohmann::json::parse(plain.out).at(0), b = nlohmann::json::parse(replaced.out).at(0);
  EXPECT_NE(a["agent_initial_position_m"]["x"], b["agent_initial_position_m"]["x"]) << "the beam noise of FILE";
  // Checked as any simulator group, with FILE's line.
  const auto bad = writeConfig(dir, "bad.cfg", "# a simulator\nsimulator = { name = \"simbody\"; beamNoise = 7.0; };\n");
  for (const char* command : {"run ", "check "})
    expectOneLineError(runSkillforge(command + config + " --simulator " + bad), 2, {bad + ":2", "beamNoise"});
}

TEST(RunCommand, ASimulatorFileWithoutASimulatorGroupIsOneLine) {
  const auto dir = testDir();
  const auto empty = writeConfig(dir, "none.cfg", "name = \"x\";\n");
  for (const std::string command :
       {"run " + shippedConfig("kicks/side_kick_left.cfg"), "check " + shippedConfig("kicks/side_kick_left.cfg"),
        "optimize " + shippedConfig("thesis/side_kick_cmaes.cfg"), "plan " + shippedConfig("plan_exp1_simbody.cfg") + " --execute",
        "calibrate " + std::string(kSourceDir) + "/domains/domain_II_simbody.cfg"})
    expectOneLineError(runSkillforge(command + " --simulator " + empty), 2, {empty + ": --simulator needs a file with simulator = {"});
}

TEST(RunCommand, AMissingBehaviourFileIsOneLineNamingIt) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "missing.cfg", "behaviour = { file = \"nowhere.xml\"; };\n");
  const auto r = runSkillforge("run '" + file + "'");
  expectOneLineError(r, 2, {(dir / "nowhere.xml").string() + ": cannot read the behaviour file"});
}

TEST(RunCommand, AnUnknownBehaviourTypeSuggestsTheKnownModels) {
  const auto dir = testDir();
  writeConfig(dir, "odd.xml", "<behavior name=\"Odd\" type=\"SlotBehaviour\"><slot delta=\"0.1\"/></behavior>\n");
  const auto file = writeConfig(dir, "odd.cfg", "behaviour = { file = \"odd.xml\"; };\n");
  const auto r = runSkillforge("run '" + file + "'");
  expectOneLineError(r, 2, {"slotbehaviour", "slot"});
}

TEST(CheckCommand, KnowsRunPlanAndOptimizeConfigs) {
  for (const auto& [config, kind] : {std::pair{"kicks/side_kick_left.cfg", "a run config"},
                                     std::pair{"plan_exp2.cfg", "a plan config"},
                                     std::pair{"thesis/side_kick_hcr.cfg", "an optimize config"}}) {
    const auto r = runSkillforge("check '" + shippedConfig(config) + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(std::string(": ok (") + kind + ")"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace skillforge::test
