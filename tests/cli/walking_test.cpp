// Issue #7: the walking behaviours on Simbody, the calibration of a domain and a plan executed
// end to end, through the real `skillforge` executable on the shipped files.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

std::string shipped(const std::string& name) { return "'" + std::string(kSourceDir) + "/" + name + "'"; }

struct Walked {
  double forward_m_s, left_m_s, turn_deg_s;
  bool fell;
};

// 20 chained runs of a walking behaviour, noise on, seeds 1..3: configs/walk/<action>.cfg, with
// the walk tuned for the server (behaviors/walk/) or the one tuned on Simbody (behaviors/walk/simbody/).
enum class WalkSet { Server, Simbody };
std::vector<Walked> walk(const std::string& action, WalkSet set = WalkSet::Simbody) {
  std::vector<Walked> out;
  const std::string behaviour = set == WalkSet::Simbody ? " --behaviour " + shipped("behaviors/walk/simbody/" + action + ".xml") : "";
  for (int seed = 1; seed <= 3; ++seed) {
    const auto r = runSkillforge("run " + shipped("configs/walk/" + action + ".cfg") + behaviour + " --json --seed " + std::to_string(seed));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (r.exit_code != 0) return out;
    const auto d = nlohmann::json::parse(r.out).at(0);
    const double t = d["behaviour_duration_s"].get<double>();
    out.push_back({d["agent_displacement_m"]["x"].get<double>() / t, d["agent_displacement_m"]["y"].get<double>() / t,
                   d["agent_turn_deg"].get<double>() / t, d["fell"].get<bool>()});
  }
  return out;
}

TEST(Walking, FrontFWalksForwardFastWithoutFalling) {
  for (const Walked& w : walk("FrontF")) {
    EXPECT_FALSE(w.fell);
    EXPECT_GT(w.forward_m_s, 0.25);  // the thesis's FrontF: 0.16 m/s
    EXPECT_GT(w.forward_m_s, 2.5 * std::abs(w.left_m_s));  // it drifts (open loop), but walks forward
  }
}

TEST(Walking, BackWalksBackward) {
  for (const Walked& w : walk("Back")) {
    EXPECT_FALSE(w.fell);
    EXPECT_LT(w.forward_m_s, -0.08);
  }
}

TEST(Walking, RotLeftTurnsCounterClockwise) {
  for (const Walked& w : walk("RotLeft")) {
    EXPECT_FALSE(w.fell);
    EXPECT_GT(w.turn_deg_s, 45);  // about 60
  }
}

TEST(Walking, SideWalkLeftGoesLeft) {
  for (const Walked& w : walk("SideWalkLeft")) {
    EXPECT_FALSE(w.fell);
    EXPECT_GT(w.left_m_s, 0.15);  // about 0.23
  }
}

// The walks tuned for the server (they hold there: tests/simspark) still walk on Simbody: none
// falls in its 20 cycles, and each goes its way.
TEST(Walking, TheServersWalksWalkOnSimbodyToo) {
  for (const std::string action : {"FrontS", "Front", "FrontF", "Back", "SideWalkLeft", "SideWalkRight", "RotLeft", "RotRight", "RotLeftS", "RotRightS"})
    for (const Walked& w : walk(action, WalkSet::Server)) {
      EXPECT_FALSE(w.fell) << action;
      if (action == "FrontF") EXPECT_GT(w.forward_m_s, 0.15) << action;  // 0.38 m/s on the server
      if (action == "Back") EXPECT_LT(w.forward_m_s, -0.05) << action;
      if (action == "RotLeft") EXPECT_GT(w.turn_deg_s, 20) << action;
      // The server turns it at 66 deg/s; Simbody at 9-35 (its floor does not hold this turn).
      if (action == "RotRight") EXPECT_LT(w.turn_deg_s, -5) << action;
      // The small turns: 22 and -20 deg/s on the server, 23 and -22 on Simbody.
      if (action == "RotLeftS") EXPECT_GT(w.turn_deg_s, 10) << action;
      if (action == "RotRightS") EXPECT_LT(w.turn_deg_s, -10) << action;
    }
}

std::string walkOptimization(const std::string& objective) {
  const std::string src = kSourceDir;
  return "name = \"w\";\nseed = 2;\nbehaviour = { file = \"" + src + "/behaviors/walk/Front.xml\"; };\n"
         "experiment = { repeat = 4; beamBall = [12.0, 9.0]; prepare = \"" + src + "/behaviors/stand.xml\"; waitAfter = 0.5; };\n" +
         objective + "\nalgorithm = \"random\";\nbudget = { evaluations = 2; };\n";
}

// leadIn: experiment k takes over from lead-in k mod n, with no pause, and is measured from there.
TEST(Walking, ALeadInRunsJustBeforeTheBehaviourAndIsNotMeasured) {
  const auto dir = testDir();
  const std::string src = kSourceDir;
  const auto config = writeConfig(dir, "chain.cfg",
      "behaviour = { file = \"" + src + "/behaviors/walk/FrontS.xml\"; };\n"
      "experiment = { numExp = 2; repeat = 2; beamBall = [12.0, 9.0]; prepare = \"" + src + "/behaviors/stand.xml\";\n"
      "  waitBefore = 0.5; waitAfter = 0.5; leadIn = [\"" + src + "/behaviors/walk/FrontF.xml\", \"\"]; };\n");
  const auto r = runSkillforge("run " + config + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto all = nlohmann::json::parse(r.out);
  ASSERT_EQ(all.size(), 2u);
  const auto& after_walk = all[0];
  const auto& from_standing = all[1];
  // The fast walk's cycle moved the agent before its measured start; the other started where it stood.
  EXPECT_GT(after_walk["agent_initial_position_m"]["x"].get<double>() -
                from_standing["agent_initial_position_m"]["x"].get<double>(), 0.05) << r.out;
  EXPECT_NEAR(after_walk["behaviour_duration_s"].get<double>(), from_standing["behaviour_duration_s"].get<double>(), 0.021);
  EXPECT_GT(after_walk["stabilization_time_s"].get<double>(), from_standing["stabilization_time_s"].get<double>());
  expectOneLineError(runSkillforge("run " + writeConfig(dir, "bad.cfg",
                         "behaviour = { file = \"" + src + "/behaviors/walk/FrontS.xml\"; };\n"
                         "experiment = { leadIn = [\"nowhere.xml\"]; };\n")),
                     2, {(dir / "nowhere.xml").string()});
}

// A lead-in may be a sequence, run in order: two fast cycles take the agent further than one.
TEST(Walking, ALeadInSequenceRunsInOrder) {
  const auto dir = testDir();
  const std::string src = kSourceDir, fast = "\"" + src + "/behaviors/walk/FrontF.xml\"";
  const auto config = writeConfig(dir, "sequence.cfg",
      "behaviour = { file = \"" + src + "/behaviors/walk/FrontS.xml\"; };\n"
      "experiment = { numExp = 2; beamBall = [12.0, 9.0]; prepare = \"" + src + "/behaviors/stand.xml\";\n"
      "  waitBefore = 0.5; waitAfter = 0.5; leadIn = (" + fast + ", [" + fast + ", " + fast + "]); };\n");
  const auto r = runSkillforge("run " + config + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto all = nlohmann::json::parse(r.out);
  ASSERT_EQ(all.size(), 2u);
  const double one = all[0]["agent_initial_position_m"]["x"].get<double>();
  const double two = all[1]["agent_initial_position_m"]["x"].get<double>();
  EXPECT_GT(two - one, 0.08) << r.out;  // about 0.15 m a cycle
  EXPECT_FALSE(all[1]["fell"].get<bool>());
  // What is not a file or a list of files is one line naming the setting.
  for (const std::string& bad : {std::string("leadIn = ({ a = 1; });"), std::string("leadIn = ((" + fast + ", 3));")})
    expectOneLineError(runSkillforge("run " + writeConfig(dir, "bad.cfg",
                           "behaviour = { file = \"" + src + "/behaviors/walk/FrontS.xml\"; };\n"
                           "experiment = { " + bad + " };\n")),
                       2, {"bad.cfg:2", "leadIn"});
}

TEST(WalkObjective, ScoresForwardProgressPerSecondLessDrift) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "w.cfg", walkOptimization("objective = { name = \"walk\"; want = \"forward\"; };"));
  const auto r = runSkillforge("optimize " + config + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  const auto& d = summary["best"]["data"];
  const double t = d["behaviour_duration_s"].get<double>();
  ASSERT_EQ(d["fell"].get<double>(), 0.0);
  // Beamed facing +x without noise: forward is x, left is y.
  EXPECT_NEAR(summary["best"]["fitness"].get<double>(),
              (d["agent_displacement_x_m"].get<double>() - std::abs(d["agent_displacement_y_m"].get<double>()) -
               0.005 * std::abs(d["agent_turn_deg"].get<double>())) / t, 1e-6);
  EXPECT_GT(d["agent_displacement_x_m"].get<double>(), 0.1);
}

// tiltWeight: each degree the torso leaned beyond tiltFree costs, so a near fall scores lower.
TEST(WalkObjective, ALeanBeyondTiltFreeCostsTiltWeightADegree) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "w.cfg", walkOptimization("objective = { name = \"walk\"; want = \"forward\"; "
                                                                 "tiltWeight = 0.01; tiltFree = 2.0; };"));
  const auto r = runSkillforge("optimize " + config + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  const auto& d = summary["best"]["data"];
  const double t = d["behaviour_duration_s"].get<double>();
  const double tilt = d["max_tilt_deg"].get<double>();
  ASSERT_EQ(d["fell"].get<double>(), 0.0);
  EXPECT_GT(tilt, 2.0);   // a walk leans a little
  EXPECT_LT(tilt, 30.0);  // and stands
  EXPECT_NEAR(summary["best"]["fitness"].get<double>(),
              (d["agent_displacement_x_m"].get<double>() - std::abs(d["agent_displacement_y_m"].get<double>()) -
               0.005 * std::abs(d["agent_turn_deg"].get<double>())) / t - 0.01 * (tilt - 2.0), 1e-6);
}

TEST(WalkObjective, AnUnknownWantListsTheKnownOnes) {
  const auto dir = testDir();
  expectOneLineError(runSkillforge("check " + writeConfig(dir, "w.cfg", walkOptimization("objective = { name = \"walk\"; want = \"up\"; };"))),
                     2, {"w.cfg:5", "want = \"up\" is none of forward, backward, left, right, turnLeft, turnRight"});
}

TEST(Calibrate, MeasuresEveryActionAndWritesADomainThePlannerReads) {
  const auto dir = testDir();
  const auto out = dir / "calibrated.cfg";
  // domain_I.cfg with its Calibration group, on the Simbody walks (it names the server's, which
  // fall on Simbody about once in 200 chained cycles since the hip yaw-pitch axis fix).
  std::string domain = readFile(std::string(kSourceDir) + "/domains/domain_I.cfg");
  for (std::size_t at; (at = domain.find("\"../behaviors/walk/")) != std::string::npos;)
    domain.replace(at, 19, "\"" + std::string(kSourceDir) + "/behaviors/walk/simbody/");
  for (std::size_t at; (at = domain.find("\"../")) != std::string::npos;)
    domain.replace(at, 4, "\"" + std::string(kSourceDir) + "/");
  std::ofstream(dir / "domain_I.cfg") << domain;
  const auto r = runSkillforge("calibrate '" + (dir / "domain_I.cfg").string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = readFile(out);
  // FrontF: previous actions and precondition kept, its cycle (0.4 s) and some 0.1 m forward measured.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("\\(\"FrontF\", \\[\"Front\", \"FrontF\"\\], \\[\"AlignedWBall\"\\], (0\\.4[0-9]+), ([0-9.]+),")))
      << text;
  EXPECT_GT(std::stod(m[2]), 0.07);
  EXPECT_NE(text.find("0 falls"), std::string::npos);
  // The calibrated domain plans (its behaviour paths are relative to where it was written).
  std::ofstream(dir / "plan.cfg") << "domain = \"calibrated.cfg\";\nstart = { x = 0.0; y = 0.0; };\n"
                                     "goal = { x = 1.0; y = 0.0; };\n";
  const auto plan = runSkillforge("plan '" + (dir / "plan.cfg").string() + "' --out '" + dir.string() + "'");
  EXPECT_EQ(plan.exit_code, 0) << plan.err;
}

TEST(PlanExecution, Experiment1ReachesTheGoalOnSimbody) {
  const auto dir = testDir();
  const auto r = runSkillforge("plan " + shipped("configs/plan_exp1_simbody.cfg") + " --execute --json --out '" +
                               dir.string() + "' --record '" + (dir / "exp1.replay.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto e = nlohmann::json::parse(r.out).at("execution");
  EXPECT_TRUE(e["reached_goal"].get<bool>());
  EXPECT_FALSE(e["fell"].get<bool>());
  EXPECT_GT(e["replans"].get<int>(), 0);
  EXPECT_NE(readFile(dir / "trajectory.svg").find("cyan: executed path"), std::string::npos);
  EXPECT_NE(readFile(dir / "exp1.replay.json").find("\"plan\""), std::string::npos);
}

// replan = "deviation": the agent keeps to its plan while it stands within replanPosition and
// replanOrientation of the pose the plan predicted, and plans again only when it does not. On
// the noisy Simbody walks experiment 1 then plans a few times instead of after all its ~25
// behaviours, and still reaches the goal.
TEST(PlanExecution, ReplanningOnDeviationKeepsToThePlanWhileOnCourse) {
  const auto dir = testDir();
  std::string config = readFile(std::string(kSourceDir) + "/configs/plan_exp1_simbody.cfg");
  for (std::size_t at; (at = config.find("\"../")) != std::string::npos;)
    config.replace(at, 4, "\"" + std::string(kSourceDir) + "/");
  const std::string every_behaviour = "replan = \"behaviour\";";
  ASSERT_NE(config.find(every_behaviour), std::string::npos);
  config.replace(config.find(every_behaviour), every_behaviour.size(), "replan = \"deviation\"; replanPosition = 0.1;");
  std::ofstream(dir / "plan.cfg") << config;
  const auto r = runSkillforge("plan '" + (dir / "plan.cfg").string() + "' --execute --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto e = nlohmann::json::parse(r.out).at("execution");
  EXPECT_TRUE(e["reached_goal"].get<bool>()) << e.dump();
  EXPECT_FALSE(e["fell"].get<bool>());
  EXPECT_GE(e["behaviours"].get<int>(), 15);
  EXPECT_LT(e["replans"].get<int>(), e["behaviours"].get<int>() / 2) << e.dump();
}

// replan = "cycle" with the anytime search and an expansion budget: the agent plans again every
// 20 ms cycle, each plan bounded by the budget (so its time does not depend on the problem), and
// still reaches the goal. The slowest replanning time is reported (docs/planning.md times it).
TEST(PlanExecution, ReplanningEveryCycleWithABudgetReachesTheGoal) {
  const auto dir = testDir();
  std::string config = readFile(std::string(kSourceDir) + "/configs/plan_exp1_simbody.cfg");
  for (std::size_t at; (at = config.find("\"../")) != std::string::npos;)
    config.replace(at, 4, "\"" + std::string(kSourceDir) + "/");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"replan = \"behaviour\";", "replan = \"cycle\";"},
                                 {"search = { name = \"astar\"; };", "search = { name = \"arastar\"; };"}}) {
    ASSERT_NE(config.find(from), std::string::npos) << from;
    config.replace(config.find(from), from.size(), to);
  }
  std::ofstream(dir / "plan.cfg") << config << "limits = { maxExpansions = 1000; };\n";
  const auto r = runSkillforge("plan '" + (dir / "plan.cfg").string() + "' --execute --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto e = j.at("execution");
  EXPECT_TRUE(e["reached_goal"].get<bool>()) << e.dump();
  EXPECT_FALSE(e["fell"].get<bool>());
  EXPECT_GT(e["replans"].get<int>(), 200);  // about one a cycle over the ~12 s walk
  EXPECT_LE(j.at("plan")["expanded"].get<int>(), 1000);
  EXPECT_GE(e["max_replanning_time_ms"].get<double>(), 0.0);
}

// The issue's bar for the thesis's experiments (table 4.3), each executed on Simbody with the
// calibrated domains: at the goal within 0.25 m and 15 degrees, no fall, the agent's centre at
// least 0.3 m from every obstacle's, and faster than the thesis's executed durations. An
// execution is chaotic (a run replans a hundred times on noisy walks: seeds 1-6 of experiment 1
// take 11-17 s, and about one run in ten falls; docs/planning.md), so the bar is on seeds 1-3: two
// of them at least reach the goal, every run that does meets the tolerances, and the median time,
// a run that misses counting as the slowest, beats the thesis's.
class ThesisExperiment : public ::testing::TestWithParam<std::pair<int, double>> {};

TEST_P(ThesisExperiment, ExecutedOnSimbodyMeetsTheIssuesBar) {
  const auto [experiment, thesis_s] = GetParam();
  const auto dir = testDir();
  std::vector<double> durations;
  for (int seed = 1; seed <= 3; ++seed) {
    const auto r = runSkillforge("plan " + shipped("configs/plan_exp" + std::to_string(experiment) + "_simbody.cfg") +
                                 " --execute --json --seed " + std::to_string(seed) + " --out '" + dir.string() + "'");
    ASSERT_LE(r.exit_code, 1) << r.err << r.out;  // 1: the execution ended without the goal
    const auto e = nlohmann::json::parse(r.out).at("execution");
    const bool reached = e["reached_goal"].get<bool>();
    durations.push_back(reached ? e["executed_duration_s"].get<double>() : HUGE_VAL);
    if (!reached) continue;
    EXPECT_FALSE(e["fell"].get<bool>()) << "seed " << seed;
    EXPECT_LE(e["position_error_m"].get<double>(), 0.25) << "seed " << seed;
    EXPECT_LE(e["orientation_error_deg"].get<double>(), 15) << "seed " << seed;
    if (!e["min_obstacle_distance_m"].is_null())
      EXPECT_GE(e["min_obstacle_distance_m"].get<double>(), 0.3) << "seed " << seed;
  }
  EXPECT_GE(std::count_if(durations.begin(), durations.end(), [](double d) { return d < HUGE_VAL; }), 2);
  std::sort(durations.begin(), durations.end());
  EXPECT_LT(durations[1], thesis_s) << "seeds 1-3: " << durations[0] << ", " << durations[1] << ", " << durations[2] << " s";
}

// Experiment 5's executed duration is not in the thesis's text: the slowest of the others bounds it.
INSTANTIATE_TEST_SUITE_P(Table4_3, ThesisExperiment,
                         ::testing::Values(std::pair{1, 16.2}, std::pair{2, 57.2}, std::pair{3, 57.3},
                                           std::pair{4, 52.1}, std::pair{5, 57.3}));

TEST(PlanExecution, ADomainWithoutBehavioursIsOneClearLine) {
  const auto dir = testDir();
  std::ofstream(dir / "domain.cfg") << "ActionsDescription = ( (\"Front\", [], [], 1.0, 0.1, 0.0, 0.0) );\n";
  std::ofstream(dir / "plan.cfg") << "domain = \"domain.cfg\";\nstart = { x = 0.0; y = 0.0; };\ngoal = { x = 1.0; y = 0.0; };\n";
  const auto r = runSkillforge("plan '" + (dir / "plan.cfg").string() + "' --execute --out '" + dir.string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("domain.cfg: action 'Front' has no behaviour to execute"), std::string::npos) << r.err;
}

TEST(PlanExecution, CheckReadsTheExecutionGroup) {
  const auto dir = testDir();
  const std::string src = kSourceDir;
  std::ofstream(dir / "plan.cfg") << "domain = \"" << src << "/domains/domain_I_simbody.cfg\";\n"
                                     "start = { x = 0.0; y = 0.0; };\ngoal = { x = 1.0; y = 0.0; };\n"
                                     "execution = { replan = \"sometimes\"; };\n";
  expectOneLineError(runSkillforge("check '" + (dir / "plan.cfg").string() + "'"), 2,
                     {"plan.cfg:4", "'replan' must be \"behaviour\", \"cycle\" or \"deviation\""});
  std::ofstream(dir / "plan2.cfg") << "domain = \"" << src << "/domains/domain_I_simbody.cfg\";\n"
                                      "start = { x = 0.0; y = 0.0; };\ngoal = { x = 1.0; y = 0.0; };\n"
                                      "execution = { maxTme = 10.0; };\n";
  expectOneLineError(runSkillforge("check '" + (dir / "plan2.cfg").string() + "'"), 2,
                     {"plan2.cfg:4", "unknown setting 'execution.maxTme'", "maxTime"});
}

TEST(PlanExecution, BehavioursForAnUnknownActionNameTheLine) {
  const auto dir = testDir();
  std::ofstream(dir / "domain.cfg") << "ActionsDescription = ( (\"Front\", [], [], 1.0, 0.1, 0.0, 0.0) );\n"
                                       "Behaviours = { Fornt = \"walk.xml\"; };\n";
  std::ofstream(dir / "plan.cfg") << "domain = \"domain.cfg\";\nstart = { x = 0.0; y = 0.0; };\ngoal = { x = 1.0; y = 0.0; };\n";
  const auto r = runSkillforge("plan '" + (dir / "plan.cfg").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("domain.cfg:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'Fornt', which is no action"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace skillforge::test
