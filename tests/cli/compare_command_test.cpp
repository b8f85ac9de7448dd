// `skillforge compare`: one run config on two simulators, side by side. The official server may
// not be installed, so the two sides here are Simbody variants: the default contact against the
// server's contact (configs/simulation/simspark_contact.cfg), and a simulator against itself.
#include <cmath>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

namespace fs = std::filesystem;

std::string shippedConfig(const std::string& name) { return std::string(kSourceDir) + "/configs/" + name; }
const std::string kKick = shippedConfig("kicks/side_kick_left.cfg");
const std::string kContact = shippedConfig("simulation/simspark_contact.cfg");

nlohmann::json compareJson(const std::string& args) {
  const auto r = runSkillforge("compare " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

// What `run --json` measures of the same experiment (compare adds the ball's distance,
// direction and the cycle count).
nlohmann::json asRunReportsIt(nlohmann::json side) {
  for (const char* added : {"ball_distance_m", "ball_direction_deg", "cycles"}) side.erase(added);
  return side;
}

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(CompareCommand, ReportsBothSidesTheirDifferencesAndTheMean) {
  const auto report = compareJson(kKick + " --simulator " + kContact);
  EXPECT_EQ(report["a"]["name"], "simbody");
  EXPECT_EQ(report["a"]["file"], kKick);  // one --simulator: A is the config's own simulator
  EXPECT_EQ(report["a"]["label"], "simbody (" + kKick + ")");
  EXPECT_EQ(report["b"]["file"], kContact);
  EXPECT_EQ(report["b"]["label"], "simbody (" + kContact + ")");
  EXPECT_EQ(report["a"]["settings"]["groundSlip"], 0.0);
  EXPECT_EQ(report["b"]["settings"]["groundSlip"], 0.005);
  EXPECT_EQ(report["failed"], 0);
  ASSERT_EQ(report["experiments"].size(), 1u);
  const auto& e = report["experiments"][0];
  const auto &a = e["a"], &b = e["b"], &d = e["difference"];

  // Each side is exactly what `run` measures on that simulator.
  const auto run_a = runSkillforge("run " + kKick + " --json");
  const auto run_b = runSkillforge("run " + kKick + " --json --simulator " + kContact);
  EXPECT_EQ(asRunReportsIt(a), nlohmann::json::parse(run_a.out).at(0));
  EXPECT_EQ(asRunReportsIt(b), nlohmann::json::parse(run_b.out).at(0));

  const double distance_a = std::hypot(a["ball_displacement_m"]["x"].get<double>(), a["ball_displacement_m"]["y"].get<double>());
  const double distance_b = std::hypot(b["ball_displacement_m"]["x"].get<double>(), b["ball_displacement_m"]["y"].get<double>());
  EXPECT_DOUBLE_EQ(a["ball_distance_m"].get<double>(), distance_a);
  EXPECT_GT(distance_a, 1.0);  // the hand-made side kick on the contact it was tuned on
  EXPECT_NEAR(a["ball_direction_deg"].get<double>(), 90.0, 10.0);  // to the left
  EXPECT_DOUBLE_EQ(d["ball_distance_m"].get<double>(), distance_b - distance_a);
  EXPECT_EQ(d["falls_agree"], a["fell"] == b["fell"]);
  EXPECT_DOUBLE_EQ(d["agent_turn_deg"].get<double>(), b["agent_turn_deg"].get<double>() - a["agent_turn_deg"].get<double>());
  EXPECT_DOUBLE_EQ(d["agent_displacement_m"]["y"].get<double>(),
                   b["agent_displacement_m"]["y"].get<double>() - a["agent_displacement_m"]["y"].get<double>());
  EXPECT_EQ(d["cycles_compared"], std::min(a["cycles"].get<int>(), b["cycles"].get<int>()));
  EXPECT_GT(d["joint_angle_rms_deg"].get<double>(), 0.0);
  EXPECT_GT(d["torso_height_rms_m"].get<double>(), 0.0);
  EXPECT_EQ(d["joint_angle_rms_per_joint_deg"].size(), 22u);
  const std::string worst = d["worst_joint"]["name"];
  for (const auto& [joint, rms] : d["joint_angle_rms_per_joint_deg"].items())
    EXPECT_LE(rms.get<double>(), d["worst_joint"]["rms_deg"].get<double>()) << joint << " is worse than " << worst;

  // One experiment: its mean is itself.
  EXPECT_EQ(report["mean"]["experiments"], 1);
  EXPECT_EQ(report["mean"]["a"]["ball_distance_m"], a["ball_distance_m"]);
  EXPECT_EQ(report["mean"]["a"]["fall_rate"], a["fell"].get<bool>() ? 1.0 : 0.0);
  EXPECT_EQ(report["mean"]["difference"]["joint_angle_rms_deg"], d["joint_angle_rms_deg"]);
}

TEST(CompareCommand, ASimulatorAgainstItselfDiffersByExactlyZero) {
  // The config is its own FILE: the same simulator on both sides, the same seeds.
  const auto report = compareJson(kKick + " --simulator " + kKick + " --seed 7");
  EXPECT_EQ(report["seed"], 7);
  const auto& e = report["experiments"].at(0);
  EXPECT_EQ(e["a"], e["b"]);
  const auto& d = e["difference"];
  EXPECT_EQ(d["falls_agree"], true);
  for (const char* key : {"ball_distance_m", "ball_direction_deg", "agent_turn_deg", "behaviour_duration_s",
                          "joint_angle_rms_deg", "torso_height_rms_m"})
    EXPECT_EQ(d[key].get<double>(), 0.0) << key;
  EXPECT_EQ(d["agent_displacement_m"]["x"].get<double>(), 0.0);
  EXPECT_EQ(d["agent_displacement_m"]["y"].get<double>(), 0.0);
  for (const auto& [joint, rms] : d["joint_angle_rms_per_joint_deg"].items()) EXPECT_EQ(rms.get<double>(), 0.0) << joint;
  EXPECT_EQ(d["cycles_compared"], e["a"]["cycles"]);
  EXPECT_GT(d["cycles_compared"].get<int>(), 100);
  EXPECT_EQ(report["mean"]["difference"]["falls_agree_rate"], 1.0);
  EXPECT_EQ(report["mean"]["difference"]["ball_distance_m"], 0.0);
}

TEST(CompareCommand, TwoSimulatorFilesAreAAndB) {
  const auto report = compareJson(kKick + " --simulator " + kContact + " --simulator " + kKick);
  EXPECT_EQ(report["a"]["file"], kContact);
  EXPECT_EQ(report["b"]["file"], kKick);
  const auto swapped = compareJson(kKick + " --simulator " + kContact);
  EXPECT_EQ(report["experiments"][0]["a"], swapped["experiments"][0]["b"]);
  EXPECT_EQ(report["experiments"][0]["b"], swapped["experiments"][0]["a"]);
}

TEST(CompareCommand, PrintsATableByDefault) {
  const auto r = runSkillforge("compare " + kKick + " --simulator " + kContact);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string part : {"A = simbody (" + kKick + ")", "B = simbody (" + kContact + ")", std::string("experiment 0"),
                                 std::string("ball distance (m)"), std::string("falls agree"),
                                 std::string("joint angles RMS (deg)"), std::string("torso height RMS (m)"),
                                 std::string("mean of 1 experiment")})
    EXPECT_NE(r.out.find(part), std::string::npos) << "missing '" << part << "' in:\n" << r.out;
}

// The CSVs stand for recordings of the server: exactly what `run --trace` writes of that side.
TEST(CompareCommand, OutWritesOverlaysTracesAsRunWritesThemAndTheReport) {
  const auto dir = testDir();
  const auto r = runSkillforge("compare " + kKick + " --simulator " + kContact + " --out " + (dir / "cmp").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = readFile(dir / "cmp" / "paths.exp0.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const std::string label : {"simbody (" + kKick + ")", "simbody (" + kContact + ")"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  for (const char* path : {"torso", "left foot", "right foot", "ball"}) EXPECT_NE(svg.find(path), std::string::npos) << path;

  ASSERT_EQ(runSkillforge("run " + kKick + " --trace " + (dir / "a.csv").string()).exit_code, 0);
  ASSERT_EQ(runSkillforge("run " + kKick + " --simulator " + kContact + " --trace " + (dir / "b.csv").string()).exit_code, 0);
  const std::string trace_a = readFile(dir / "cmp" / "a.exp0.csv"), trace_b = readFile(dir / "cmp" / "b.exp0.csv");
  EXPECT_EQ(firstLine(trace_a), firstLine(readFile(dir / "a.csv")));
  EXPECT_EQ(firstLine(trace_b), firstLine(readFile(dir / "a.csv")));
  EXPECT_TRUE(trace_a == readFile(dir / "a.csv")) << "A's CSV is not run --trace's";  // not the whole files
  EXPECT_TRUE(trace_b == readFile(dir / "b.csv")) << "B's CSV is not run --trace's";

  const auto report = nlohmann::json::parse(readFile(dir / "cmp" / "report.json"));
  EXPECT_EQ(lines(trace_a), report["experiments"][0]["a"]["cycles"].get<std::size_t>() + 1);  // and the header
  EXPECT_EQ(lines(trace_b), report["experiments"][0]["b"]["cycles"].get<std::size_t>() + 1);
  EXPECT_EQ(report, compareJson(kKick + " --simulator " + kContact));
}

// A server replaced mid-experiment: the experiment runs again, and what the first attempt
// recorded is in neither the report nor the CSV (the protocol test server, which answers like the
// recorded rcssserver3d, the same way every time).
TEST(CompareCommand, AServerReplacedMidExperimentLeavesOnlyTheRerunInTheRecording) {
  const auto dir = testDir();
  const std::string captures = std::string(kSourceDir) + "/tests/data/simspark-captures";
  // The settings files a started server gets, with the lines SkillForge changes (the test server
  // is installed with none).
  writeConfig(dir, "spark.rb", "$agentSyncMode = false\n$serverMultiThreadedMode = true\n$monitorStep = 0.04\n");
  writeConfig(dir, "rcssserver3d.rb", "$enableRealTimeMode = true\n");
  writeConfig(dir, "naosoccersim.rb", "addSoccerVar('BeamNoiseXY',0.05)\naddSoccerVar('BeamNoiseAngle',10.0)\n");
  const auto server = [&](const std::string& name, const std::string& failure) {
    return writeConfig(dir, name, "simulator = { name = \"simspark\"; timeout = 1.0; serverSettings = \"" + dir.string() +
                                      "\"; serverCommand = \"" + std::string(kFakeSimsparkServer) + " --captures " +
                                      captures + " --log " + (dir / (name + ".log")).string() + failure + "\"; };\n");
  };
  const auto steady = server("steady.cfg", "");
  const auto crashing = server("crashing.cfg", " --die-after 30 --once " + (dir / "failed-once").string());
  const auto config = writeConfig(dir, "stand.cfg",
                                  "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n"
                                  "experiment = { beamBall = [0.5, 0.0]; waitBefore = 1.0; waitAfter = 0.5; };\n");
  const auto r = runSkillforge("compare " + config + " --simulator " + steady + " --simulator " + crashing + " --json --out " +
                               (dir / "cmp").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "failed-once"));  // B's first server did crash
  const auto e = nlohmann::json::parse(r.out).at("experiments").at(0);
  EXPECT_GT(e["a"]["cycles"].get<int>(), 30);
  EXPECT_EQ(e["b"]["cycles"], e["a"]["cycles"]);
  EXPECT_EQ(e["difference"]["joint_angle_rms_deg"].get<double>(), 0.0);
  const std::string trace_b = readFile(dir / "cmp" / "b.exp0.csv");
  EXPECT_EQ(lines(trace_b), e["b"]["cycles"].get<std::size_t>() + 1);
  EXPECT_TRUE(trace_b == readFile(dir / "cmp" / "a.exp0.csv")) << "B's rerun is not A's run";
}

TEST(CompareCommand, AnExperimentThatFailsIsReportedWithExitCodeOne) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "short.cfg",
                                  "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/side_kick_left.xml\"; };\n"
                                  "experiment = { maxBehaviourTime = 0.2; waitBefore = 0.1; };\n");
  const auto r = runSkillforge("compare " + config + " --simulator " + kContact + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["failed"], 1);
  EXPECT_EQ(report["experiments"][0]["failed"], true);
  EXPECT_NE(report["experiments"][0]["b"]["failure"].get<std::string>().find("maxBehaviourTime"), std::string::npos);
  EXPECT_EQ(report["mean"]["experiments"], 0);  // a cut-short experiment is in no mean
}

TEST(CompareCommand, BadInputIsOneLineWithExitCodeTwo) {
  const auto dir = testDir();
  const auto none = writeConfig(dir, "none.cfg", "name = \"x\";\n");
  expectOneLineError(runSkillforge("compare " + shippedConfig("plan_exp1_simbody.cfg") + " --simulator " + kContact), 2,
                     {shippedConfig("plan_exp1_simbody.cfg"), "compare needs a run config", "plan config"});
  expectOneLineError(runSkillforge("compare " + shippedConfig("benchmarks/rosenbrock4_random.cfg") + " --simulator " + kContact),
                     2, {shippedConfig("benchmarks/rosenbrock4_random.cfg"), "compare needs a run config", "benchmark"});
  expectOneLineError(runSkillforge("compare " + kKick + " --simulator " + none), 2,
                     {none + ": --simulator needs a file with simulator = {"});
  expectOneLineError(runSkillforge("compare " + kKick + " --simulator " + kContact + " --simulator " + none), 2,
                     {none + ": --simulator needs a file with simulator = {"});
  expectOneLineError(runSkillforge("compare " + kKick), 2, {"compare needs --simulator FILE"});
  expectOneLineError(runSkillforge("compare " + kKick + " --simulator " + kContact + " --simulator " + kContact +
                                   " --simulator " + kContact),
                     2, {"compare needs --simulator FILE", "3 given"});
}

}  // namespace
}  // namespace skillforge::test
