// `skillforge optimize` on a behaviour in the simulator: Lua objectives and their errors, a seed
// that repeats a run whatever the thread count, and a killed run resumed to the same end.
#include <chrono>
#include <csignal>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

namespace fs = std::filesystem;

std::string sideKickConfig(const std::string& extra, const std::string& objective = "objective = \"sideKick\";") {
  const std::string src = kSourceDir;
  return "name = \"side\";\nseed = 4;\n"
         "behavior = \"" + src + "/behaviors/side_kick_left.xml\";\n"
         "slots = [\"legOut\", \"strike\"];\n" + objective + "\n"
         "algorithm = \"hcr\";\nnumExp = 2;\nuseGyroStabilization = true;\nwaitAfter = 3.0;\n"
         "beamBall = [0.03, 0.16];\n"
         "simulator = { name = \"simbody\"; beamNoise = 0.003; jointNoise = 0.1; };\n"
         "experiment = { prepare = \"" + src + "/behaviors/stand.xml\"; };\n" + extra;
}

fs::path writeLua(const fs::path& dir, const std::string& text) {
  const fs::path file = dir / "objective.lua";
  std::ofstream(file) << text;
  return file;
}

TEST(OptimizeBehaviour, AShortSideKickRunImprovesAndLeavesItsFiles) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "side.cfg", sideKickConfig("nMax = 12;\nvalidation = 4;\n"));
  const auto r = runSkillforge("optimize '" + config + "' --out '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("validated on 4 fresh experiments each"), std::string::npos) << r.out;
  for (const char* file : {"log.csv", "summary.json", "best.xml", "fitness.svg"})
    EXPECT_TRUE(fs::exists(dir / "run" / file)) << file;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["evaluations"], 12);
  EXPECT_GE(summary["best"]["fitness"].get<double>(), summary["initial_fitness"].get<double>());
  EXPECT_GT(summary["best_behaviour"]["ball_displacement_m"]["y"].get<double>(), 0.5);
  EXPECT_GT(summary["simulated_time_s"].get<double>(), 12 * 2 * 1.5);  // 24 experiments of seconds each
  // The start and the best scored again on fresh experiments: numbers of their own.
  const auto& validation = summary["validation"];
  EXPECT_EQ(validation["experiments"], 4);
  EXPECT_TRUE(validation["initial"]["fitness"].is_number());
  EXPECT_TRUE(validation["best"]["behaviour"]["ball_distance_m"].is_number());
  EXPECT_NE(validation["best"]["fitness"], summary["best"]["fitness"]);
  // The best behaviour loads back as a behaviour.
  const auto again = writeConfig(dir, "again.cfg",
      "behaviour = { file = \"" + (dir / "run" / "best.xml").string() + "\"; };\nexperiment = { waitAfter = 0.5; };\n");
  EXPECT_EQ(runSkillforge("run '" + again + "'").exit_code, 0);
}

// Stages: a second optimization starts from the first's best.xml (--behaviour), as a run on
// the official server refines what the embedded simulator found; `run --behaviour` runs it.
TEST(OptimizeBehaviour, ASecondStageStartsFromTheFirstsBest) {
  const auto dir = testDir();
  // No re-evaluations: a lucky second evaluation of the start would be the run's best, and its
  // best.xml the start again.
  const auto config = writeConfig(dir, "side.cfg", sideKickConfig("nMax = 8;\nreevaluate = 0;\n"));
  ASSERT_EQ(runSkillforge("optimize '" + config + "' --out '" + (dir / "one").string() + "'").exit_code, 0);
  const fs::path best = dir / "one" / "best.xml";
  const auto two = runSkillforge("optimize '" + config + "' --behaviour '" + best.string() + "' --out '" +
                                 (dir / "two").string() + "'");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const auto first = nlohmann::json::parse(readFile(dir / "one" / "summary.json"));
  const auto second = nlohmann::json::parse(readFile(dir / "two" / "summary.json"));
  EXPECT_EQ(second["problem"]["file"], fs::absolute(best).lexically_normal().string());
  // Both starts run the same experiments (same seed): stage two's scores otherwise, from stage one's best.
  ASSERT_GT(first["best"]["fitness"].get<double>(), first["initial_fitness"].get<double>());
  EXPECT_NE(second["initial_fitness"].get<double>(), first["initial_fitness"].get<double>());

  const auto ran = runSkillforge("run '" + config + "' --json --behaviour '" + best.string() + "'");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const auto hand_made = runSkillforge("run '" + config + "' --json");
  EXPECT_NE(nlohmann::json::parse(ran.out), nlohmann::json::parse(hand_made.out));
  expectOneLineError(runSkillforge("run '" + config + "' --behaviour '" + (dir / "none.xml").string() + "'"), 2,
                     {(dir / "none.xml").string() + ": no such behaviour file (given with --behaviour)"});
}

TEST(OptimizeBehaviour, TheSameSeedGivesTheSameLogWhateverTheThreadCount) {
  const auto dir = testDir();
  const auto one = writeConfig(dir, "one.cfg", sideKickConfig("nMax = 6;\nnumThread = 1;\n"));
  const auto two = writeConfig(dir, "two.cfg", sideKickConfig("nMax = 6;\nnumThread = 2;\n"));
  ASSERT_EQ(runSkillforge("optimize '" + one + "' --out '" + (dir / "a").string() + "'").exit_code, 0);
  ASSERT_EQ(runSkillforge("optimize '" + two + "' --out '" + (dir / "b").string() + "'").exit_code, 0);
  ASSERT_EQ(runSkillforge("optimize '" + two + "' --out '" + (dir / "c").string() + "'").exit_code, 0);
  const std::string a = readFile(dir / "a" / "log.csv");
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 6);
  EXPECT_EQ(a, readFile(dir / "b" / "log.csv"));
  EXPECT_EQ(a, readFile(dir / "c" / "log.csv"));
}

TEST(OptimizeBehaviour, AKilledRunResumesToTheSameEnd) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "side.cfg", sideKickConfig("nMax = 40;\n"));
  ASSERT_EQ(runSkillforge("optimize '" + config + "' --out '" + (dir / "whole").string() + "'").exit_code, 0);

  // The same run, killed (SIGKILL: no chance to tidy up) once it has logged some evaluations.
  const fs::path killed = dir / "killed";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    execl(kSkillforgeExe, kSkillforgeExe, "optimize", config.c_str(), "--out", killed.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string log = readFile(killed / "log.csv");
    if (std::count(log.begin(), log.end(), '\n') > 10) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string partial = readFile(killed / "log.csv");
  ASSERT_LT(std::count(partial.begin(), partial.end(), '\n'), 41) << "killed too late to test anything";

  const auto resumed = runSkillforge("optimize '" + config + "' --resume '" + killed.string() + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed after"), std::string::npos) << resumed.out;
  EXPECT_EQ(readFile(killed / "log.csv"), readFile(dir / "whole" / "log.csv"));
  const auto a = nlohmann::json::parse(readFile(killed / "summary.json"));
  const auto b = nlohmann::json::parse(readFile(dir / "whole" / "summary.json"));
  EXPECT_EQ(a["best"], b["best"]);
}

// The run directory's inputs.json records what the results depend on; a resume with anything
// different is refused with exit 2, naming what changed, and the run's files are left as they were.
TEST(OptimizeBehaviour, ResumingWithAChangedInputIsRefusedNamingIt) {
  const auto dir = testDir();
  const std::string src = kSourceDir;
  fs::copy_file(src + "/behaviors/side_kick_left.xml", dir / "kick.xml");
  writeLua(dir, "function objective(exp)\n  return exp.ball_displacement_m.y\nend\n");
  const std::string base = "name = \"side\";\nseed = 4;\nbehavior = \"kick.xml\";\nslots = [\"strike\"];\n"
                           "objectiveScript = \"objective.lua\";\nalgorithm = \"hcr\";\nnMax = 3;\nwaitAfter = 1.0;\n"
                           "beamBall = [0.03, 0.16];\nexperiment = { prepare = \"" + src + "/behaviors/stand.xml\"; };\n";
  const auto config = writeConfig(dir, "side.cfg", base + "numExp = 2;\n");
  const fs::path run = dir / "run";
  ASSERT_EQ(runSkillforge("optimize '" + config + "' --out '" + run.string() + "'").exit_code, 0);
  ASSERT_TRUE(fs::exists(run / "inputs.json"));
  const std::string log = readFile(run / "log.csv");
  const auto resume = [&](const std::string& extra) {
    return runSkillforge("optimize '" + config + "' --resume '" + run.string() + "'" + extra);
  };
  EXPECT_EQ(resume("").exit_code, 0);  // the same inputs: it finishes as it was

  expectOneLineError(resume(" --seed 99"), 2, {"inputs.json: the run was started with other inputs", "seed in force: 4 -> 99"});
  writeConfig(dir, "side.cfg", base + "numExp = 5;\n");
  expectOneLineError(resume(""), 2, {"inputs.json", "numExp: 2 -> 5"});
  writeConfig(dir, "side.cfg", base + "numExp = 2;\n");
  std::ofstream(dir / "objective.lua", std::ios::app) << "-- another objective\n";
  // objectiveScript is read as the lua objective's script (the thesis's keys), and named so.
  expectOneLineError(resume(""), 2, {"inputs.json", "objective.script: the file's content changed"});
  writeLua(dir, "function objective(exp)\n  return exp.ball_displacement_m.y\nend\n");
  std::ofstream(dir / "kick.xml", std::ios::app) << "<!-- edited -->\n";
  expectOneLineError(resume(""), 2, {"inputs.json", "behaviour.file: the file's content changed"});
  EXPECT_EQ(readFile(run / "log.csv"), log);  // nothing of the run was touched
}

// A longer budget is refused unless asked for with --budget; then the resumed run ends as an
// uninterrupted run of that budget does, byte for byte.
TEST(OptimizeBehaviour, ALongerBudgetIsGivenExplicitly) {
  const auto dir = testDir();
  const std::string base = "name = \"b\";\nseed = 3;\nproblem = { function = \"sphere\"; dimension = 4; };\n"
                           "algorithm = { name = \"cmaes\"; };\n";
  const auto short_config = writeConfig(dir, "short.cfg", base + "budget = { evaluations = 60; };\n");
  const auto long_config = writeConfig(dir, "long.cfg", base + "budget = { evaluations = 150; };\n");
  ASSERT_EQ(runSkillforge("optimize '" + short_config + "' --out '" + (dir / "run").string() + "'").exit_code, 0);
  ASSERT_EQ(runSkillforge("optimize '" + long_config + "' --out '" + (dir / "whole").string() + "'").exit_code, 0);
  expectOneLineError(runSkillforge("optimize '" + long_config + "' --resume '" + (dir / "run").string() + "'"), 2,
                     {"budget.evaluations: 60 -> 150", "--budget N"});
  const auto r = runSkillforge("optimize '" + short_config + "' --resume '" + (dir / "run").string() + "' --budget 150");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readFile(dir / "run" / "log.csv"), readFile(dir / "whole" / "log.csv"));
}

// A run on the fault fixture simulator (tests/fixtures/plugins/diverging_simulator.cpp), which
// breaks in the experiments whose seed is a multiple of `every`: `mode` "nan", "throw", "crash" or
// "hang"; `executor` is the executor group's settings.
std::string faultConfig(const fs::path& dir, const std::string& name, const std::string& mode, int every,
                        const std::string& algorithm, int evaluations, const std::string& executor) {
  return writeConfig(dir, name + ".cfg",
      "name = \"" + name + "\";\nseed = 1;\nplugins = [\"" + std::string(kFixturePluginDir) + "/skillforge_simulator_diverging.so\"];\n"
      "simulator = { name = \"diverging\"; mode = \"" + mode + "\"; every = " + std::to_string(every) + "; };\n"
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/side_kick_left.xml\"; slots = [\"strike\"]; };\n"
      "objective = \"sideKick\";\nexperiment = { numExp = 1; waitAfter = 0.5; };\nalgorithm = \"" + algorithm + "\";\n"
      "budget = { evaluations = " + std::to_string(evaluations) + "; };\nexecutor = { " + executor + " };\n");
}

// A simulation that diverges (its state turns to NaN, or its step throws, as a physics library
// that blows up does) fails that evaluation, named in the log, and the run goes on: on the
// serial and the threads executor alike, with the same log (the mpi one: mpi_executor_test.sh).
class DivergingSimulation : public ::testing::TestWithParam<const char*> {};

TEST_P(DivergingSimulation, FailsTheEvaluationAndTheRunGoesOn) {
  const auto dir = testDir();
  const auto config = [&](const std::string& executor) {
    return faultConfig(dir, executor, GetParam(), 3, "random", 12,
                       "name = \"" + executor + "\";" +
                           (executor == "threads" ? " threads = 2;" : executor == "processes" ? " processes = 2;" : ""));
  };
  std::string serial_log;
  double serial_simulated_s = 0;
  for (const std::string executor : {"serial", "threads", "processes"}) {
    const auto r = runSkillforge("optimize '" + config(executor) + "' --out '" + (dir / executor).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << executor << ": " << r.err;
    const std::string log = readFile(dir / executor / "log.csv");
    int failed = 0, scored = 0;
    std::istringstream rows(log);
    std::string row;
    std::getline(rows, row);  // the header
    while (std::getline(rows, row)) (row.find("the simulation diverged") != std::string::npos ||
                                     row.find("blew up") != std::string::npos ? failed : scored)++;
    EXPECT_EQ(failed + scored, 12) << executor;
    EXPECT_GE(failed, 1) << executor << "\n" << log;
    EXPECT_GE(scored, 1) << executor << "\n" << log;
    EXPECT_NE(log.find("simulator 'diverging'"), std::string::npos) << log;  // the plugin is named
    // The simulated time travels with each evaluation, from a child process too.
    const double simulated_s =
        nlohmann::json::parse(readFile(dir / executor / "summary.json"))["simulated_time_s"].get<double>();
    EXPECT_GT(simulated_s, 0) << executor;
    if (executor == "serial") {
      serial_log = log;
      serial_simulated_s = simulated_s;
    } else {
      EXPECT_EQ(log, serial_log);
      EXPECT_EQ(simulated_s, serial_simulated_s) << executor;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Faults, DivergingSimulation, ::testing::Values("nan", "throw"));

// With the processes executor a plugin that crashes (a segfault in step()) fails that evaluation
// only, named with the plugin call and the signal, and the run ends normally.
TEST(OptimizeBehaviour, WithProcessesACrashFailsOneEvaluationAndTheRunGoesOn) {
  const auto dir = testDir();
  const auto config = faultConfig(dir, "crash", "crash", 17, "random", 50, "name = \"processes\"; processes = 2;");
  const auto r = runSkillforge("optimize '" + config + "' --out '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string log = readFile(dir / "run" / "log.csv");
  const std::string crash = "the evaluation's process died of signal 11 (Segmentation fault in simulator 'diverging' step())";
  std::size_t crashed = 0;
  for (std::size_t at = log.find(crash); at != std::string::npos; at = log.find(crash, at + 1)) ++crashed;
  EXPECT_GE(crashed, 1u) << log;
  EXPECT_LE(crashed, 5u) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 51) << log;  // the header and all 50 evaluations
}

// ... and one that hangs is killed after the executor's timeout, that evaluation failed.
TEST(OptimizeBehaviour, WithProcessesAHangIsKilledAfterTheTimeout) {
  const auto dir = testDir();
  const auto config = faultConfig(dir, "hang", "hang", 17, "random", 20, "name = \"processes\"; processes = 2; timeout = 1.0;");
  const auto r = runSkillforge("optimize '" + config + "' --out '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string log = readFile(dir / "run" / "log.csv");
  EXPECT_NE(log.find("took longer than the processes executor's timeout"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 21) << log;
}

// A plugin that crashes the process (a segfault in step()): the run cannot go on in that process,
// but it ends with one line naming the plugin call and the signal, and log.csv keeps what was done.
TEST(OptimizeBehaviour, ACrashInAPluginIsNamedAndTheLogKept) {
  const auto dir = testDir();
  const auto config = faultConfig(dir, "crash", "crash", 3, "hcr", 12, "name = \"threads\"; threads = 2;");
  const auto r = runSkillforge("optimize '" + config + "' --out '" + (dir / "run").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("skillforge: crashed: Segmentation fault in simulator 'diverging' step()"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("log.csv"), std::string::npos) << r.err;
  const std::string log = readFile(dir / "run" / "log.csv");
  EXPECT_EQ(log.rfind("evaluation,iteration,fitness", 0), 0u) << log;
  EXPECT_NE(log.find("\n0,0,"), std::string::npos) << log;  // the start, evaluated before the crash
  EXPECT_TRUE(fs::exists(dir / "run" / "inputs.json"));
}

TEST(OptimizeBehaviour, ALuaObjectiveScoresTheExperiment) {
  const auto dir = testDir();
  writeLua(dir, "function objective(exp)\n  return exp.ball_displacement_m.y - math.abs(exp.ball_displacement_m.x)\nend\n");
  const auto config = writeConfig(dir, "side.cfg", sideKickConfig("nMax = 3;\n", "objectiveScript = \"objective.lua\";"));
  const auto r = runSkillforge("optimize '" + config + "' --out '" + (dir / "run").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(readFile(dir / "run" / "summary.json"));
  const auto& best = summary["best"]["data"];
  EXPECT_NEAR(summary["best"]["fitness"].get<double>(),
              best["ball_displacement_y_m"].get<double>() - std::abs(best["ball_displacement_x_m"].get<double>()), 0.5);
}

struct LuaCase {
  std::string name, script, message;
  int exit_code;
};

class LuaErrors : public ::testing::TestWithParam<LuaCase> {};

TEST_P(LuaErrors, AreOneLineWithTheFileAndLineAndKeepTheLog) {
  const auto dir = testDir();
  const fs::path lua = writeLua(dir, GetParam().script);
  const auto config = writeConfig(dir, "side.cfg", sideKickConfig("nMax = 3;\n", "objectiveScript = \"objective.lua\";"));
  const auto r = runSkillforge("optimize '" + config + "' --out '" + (dir / "run").string() + "'");
  std::string expected = GetParam().message;
  const auto at = expected.find("FILE");
  if (at != std::string::npos) expected.replace(at, 4, lua.string());
  expectOneLineError(r, GetParam().exit_code, {expected});
  if (fs::exists(dir / "run")) {  // errors found while evaluating: the failing evaluation is logged
    EXPECT_NE(readFile(dir / "run" / "log.csv").find("objective"), std::string::npos);
    EXPECT_NE(readFile(dir / "run" / "summary.json").find("\"stop_reason\": \"failed:"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Objective, LuaErrors,
    ::testing::Values(
        LuaCase{"SyntaxError", "function objective(exp)\n  return 1 +\nend\n", "FILE:3: unexpected symbol near 'end'", 2},
        LuaCase{"NoObjectiveFunction", "function score(exp) return 1 end\n", "FILE: defines no function objective(exp)", 2},
        LuaCase{"RuntimeError", "function objective(exp)\n  return exp.no_such_field.x\nend\n",
                "FILE:2: attempt to index a nil value (field 'no_such_field')", 2},
        LuaCase{"ReturnsAString", "function objective(exp) return 'far' end\n", "FILE: objective() returned string, not a number", 2},
        LuaCase{"ReturnsNaN", "function objective(exp) return 0/0 end\n", "FILE: objective() returned", 2},
        LuaCase{"EndlessLoop", "function objective(exp)\n  while true do end\nend\n", "more than 10 million instructions", 2}),
    [](const ::testing::TestParamInfo<LuaCase>& info) { return info.param.name; });

TEST(OptimizeBehaviour, AMissingObjectiveScriptIsNamed) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "side.cfg", sideKickConfig("nMax = 3;\n", "objectiveScript = \"nowhere.lua\";"));
  expectOneLineError(runSkillforge("check '" + config + "'"), 2, {(dir / "nowhere.lua").string() + ": cannot open the objective script"});
}

TEST(OptimizeBehaviour, AnUnknownAlgorithmListsTheNames) {
  const auto dir = testDir();
  auto text = sideKickConfig("nMax = 3;\n");
  text.replace(text.find("\"hcr\""), 5, "\"hillclimb\"");
  const auto config = writeConfig(dir, "side.cfg", text);
  expectOneLineError(runSkillforge("check '" + config + "'"), 2, {"unknown optimizer 'hillclimb'", "cmaes, de, ga, hc, hcr"});
}

TEST(OptimizeBehaviour, BadAlgorithmParametersNameTheLine) {
  const auto dir = testDir();
  auto text = sideKickConfig("nMax = 3;\npopSize = 4;\nnElite = 5;\n");
  text.replace(text.find("\"hcr\""), 5, "\"ga\"");
  const auto config = writeConfig(dir, "side.cfg", text);
  expectOneLineError(runSkillforge("check '" + config + "'"), 2, {"side.cfg:", "'nElite' = 5 must be smaller than 'popSize' = 4"});
}

}  // namespace
}  // namespace skillforge::test
