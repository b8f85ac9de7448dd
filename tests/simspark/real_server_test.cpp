// The simspark simulator on the official server, rcssserver3d, where one is installed (on PATH,
// in /usr/local/bin or /opt/rcssserver3d/bin: ../shared/rcssserver3d/install.sh puts one there,
// and .ci/run runs it). Without one every test here is skipped, saying why.
//
// Each test starts the server through a wrapper, bin/rcssserver3d in its own folder, which logs
// every start with the server's pid and then becomes the server (exec): so a test can count
// the servers a command started, find them, kill one, and see that none is left.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <future>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_expect.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

namespace fs = std::filesystem;

// The installed server, found as the simspark plugin finds it; empty when there is none.
fs::path installedServer() {
  std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  std::vector<std::string> folders;
  for (std::string folder; std::getline(path, folder, ':');) folders.push_back(folder);
  for (const char* usual : {"/usr/local/bin", "/opt/rcssserver3d/bin"}) folders.emplace_back(usual);
  for (const std::string& folder : folders)
    if (::access((fs::path(folder) / "rcssserver3d").c_str(), X_OK) == 0) return fs::canonical(fs::path(folder) / "rcssserver3d");
  return {};
}

#define REQUIRE_REAL_SERVER()                                                                                   \
  if (installedServer().empty())                                                                               \
  GTEST_SKIP() << "rcssserver3d is not installed (not on PATH, nor in /usr/local/bin or /opt/rcssserver3d/bin); " \
                  "../shared/rcssserver3d/install.sh installs one"

class Wrapper {
 public:
  // `settings`: more of the simulator group, e.g. "beamNoise = 0.01; " (the server's beam noise).
  explicit Wrapper(const fs::path& dir, const std::string& settings = "") : dir_(dir) {
    const fs::path server = installedServer();
    fs::create_directories(dir / "bin");
    fs::create_directory_symlink(server.parent_path().parent_path() / "share", dir / "share");
    std::ofstream(dir / "bin" / "rcssserver3d") << "#!/bin/sh\necho $$ >> '" << (dir / "servers.log").string()
                                                 << "'\nexec '" << server.string() << "' \"$@\"\n";
    fs::permissions(dir / "bin" / "rcssserver3d", fs::perms::owner_all);
    std::ofstream(simulatorFile()) << "simulator = { name = \"simspark\"; serverCommand = \"" << (dir / "bin" / "rcssserver3d").string()
                                   << "\"; " << settings << "};\n";
  }
  fs::path simulatorFile() const { return dir_ / "simspark.cfg"; }
  std::string option() const { return " --simulator " + simulatorFile().string(); }

  std::vector<pid_t> started() const {
    std::ifstream in(dir_ / "servers.log");
    std::vector<pid_t> pids;
    for (pid_t pid; in >> pid;) pids.push_back(pid);
    return pids;
  }
  int running() const {
    int n = 0;
    for (pid_t pid : started()) n += ::kill(pid, 0) == 0 ? 1 : 0;
    return n;
  }

 private:
  fs::path dir_;
};

std::string shipped(const std::string& config) { return std::string(kSourceDir) + "/configs/" + config; }

nlohmann::json firstExperiment(const CommandResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json all = nlohmann::json::parse(r.out);
  EXPECT_TRUE(all.at(0)["failure"].is_null()) << all.dump();
  return all.at(0);
}

// What `plan --execute --json` reports of the execution (parsing fails the test if it failed).
nlohmann::json planExecution(const CommandResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  return nlohmann::json::parse(r.out).at("execution");
}

TEST(RealServer, ARunStartsOneServerLeavesNoneAndRecordsEveryBody) {
  REQUIRE_REAL_SERVER();
  const auto dir = testDir();
  const Wrapper server(dir);
  const auto check = runSkillforge("check " + shipped("kicks/side_kick_left.cfg") + server.option());
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(server.started().size(), 0u) << "check started a server";

  const auto replay = dir / "side.replay.json";
  firstExperiment(runSkillforge("run " + shipped("kicks/side_kick_left.cfg") + server.option() + " --json --record " +
                                replay.string()));
  EXPECT_EQ(server.started().size(), 1u);
  EXPECT_EQ(server.running(), 0) << "a server was left running";
  const nlohmann::json r = nlohmann::json::parse(readFile(replay));
  ASSERT_EQ(r["bodies"].size(), 23u);
  const auto& frame = r["frames"].at(100);
  EXPECT_EQ(frame.size(), 4u + 23u * 7u) << "a frame is the time, the ball and 23 poses";
  // The torso stands 0.38 m high at the start, the left foot beside it near the floor (mm).
  EXPECT_NEAR(r["frames"].at(5)[6].get<double>(), 384, 15);
  EXPECT_LT(r["frames"].at(5)[4 + 22 * 7 + 2].get<double>(), 40);
}

// The shipped kicks hold on the server (docs/results.md): tuned on its twin, validated there.
TEST(RealServer, TheOptimizedForwardKickKicksAndRepeatsExactly) {
  REQUIRE_REAL_SERVER();
  const auto dir = testDir();
  const Wrapper server(dir);
  const std::string command = "run " + shipped("kicks/forward_kick_right_optimized.cfg") + server.option() + " --json";
  const auto first = runSkillforge(command);
  const nlohmann::json kick = firstExperiment(first);
  EXPECT_GT(kick["ball_displacement_m"]["x"].get<double>(), 4.5) << kick.dump();
  EXPECT_FALSE(kick["fell"].get<bool>());
  EXPECT_EQ(runSkillforge(command).out, first.out) << "two fresh servers, the same experiment";
}

TEST(RealServer, TheOptimizedSideKickKicksWithoutFalling) {
  REQUIRE_REAL_SERVER();
  const Wrapper server(testDir());
  const nlohmann::json kick =
      firstExperiment(runSkillforge("run " + shipped("kicks/side_kick_left_optimized.cfg") + server.option() + " --json"));
  EXPECT_GT(kick["ball_displacement_m"]["y"].get<double>(), 2.5) << kick.dump();
  EXPECT_FALSE(kick["fell"].get<bool>());
}

// The 4 m kick (thesis table 3.8) lands within 0.3 m of 4 m straight ahead (4.09 m), standing.
TEST(RealServer, TheFourMetreKickLandsWithinThirtyCentimetres) {
  REQUIRE_REAL_SERVER();
  const Wrapper server(testDir());
  const nlohmann::json kick =
      firstExperiment(runSkillforge("run " + shipped("kicks/distance_kick_4m_optimized.cfg") + server.option() + " --json"));
  const double x = kick["ball_displacement_m"]["x"].get<double>(), y = kick["ball_displacement_m"]["y"].get<double>();
  EXPECT_LT(std::hypot(x - 4.0, y), 0.3) << kick.dump();
  EXPECT_FALSE(kick["fell"].get<bool>());
}

// The fast walk, 20 cycles from standing, as configs/walk/FrontF.cfg runs it: no fall, and
// faster than the 0.35 m/s.
TEST(RealServer, TheFastWalkStandsItsTwentyCycles) {
  REQUIRE_REAL_SERVER();
  const auto dir = testDir();
  const Wrapper server(dir);
  const nlohmann::json walk = firstExperiment(runSkillforge("run " + shipped("walk/FrontF.cfg") + server.option() + " --json"));
  EXPECT_FALSE(walk["fell"].get<bool>()) << walk.dump();
  EXPECT_GT(walk["agent_displacement_m"]["x"].get<double>(), 0.35 * walk["behaviour_duration_s"].get<double>()) << walk.dump();
  EXPECT_EQ(server.running(), 0);
}

// A thesis plan (experiment 1: 3 m to a point beside the start) walked on the server with the
// walks tuned for it and the domain calibrated there, keeping to the plan while on course
// (replan = "deviation"): it reaches the goal without a fall (14.0 s, 27 behaviours, 2 replans).
// With beam noise experiment 1 reached it in 46 of 48 runs on the server (docs/walking.md).
TEST(RealServer, APlanIsWalkedToTheGoal) {
  REQUIRE_REAL_SERVER();
  const Wrapper server(testDir());
  const nlohmann::json e =
      planExecution(runSkillforge("plan " + shipped("plan_exp1_simspark.cfg") + " --execute --json" + server.option()));
  EXPECT_GE(e["behaviours"].get<int>(), 10) << e.dump();
  EXPECT_LT(e["replans"].get<int>(), e["behaviours"].get<int>() - 1) << e.dump();  // it kept to a plan a while
  EXPECT_TRUE(e["reached_goal"].get<bool>()) << e.dump();
  EXPECT_FALSE(e["fell"].get<bool>()) << e.dump();
  EXPECT_LE(e["position_error_m"].get<double>(), 0.2) << e.dump();  // the config's tolerance
  EXPECT_EQ(server.running(), 0);
}

// The thesis's experiment 4 (7.3 m past two obstacles, domain II) on the server as a match starts
// it: the agent beamed about 1 cm / 2 deg off (simspark_beam_noise.cfg), seeds 1-8, two at a
// time. Each run repeats exactly with its seed, but whether a run reaches the goal is a draw of
// a chaotic walk: over seeds 1-96 the shipped walks and planner reach it in 67 of 96 (7 of these
// 8; with the planner before, 64 of 96 and 3 of these 8), and the
// noise-free run is one more draw (docs/walking.md, "Plans on the server"). So this test catches a
// broken chain (planning, execution, replanning on the server), not a change of odds, which
// bench/plan_odds.sh measures: at least 3 of the 8 reach the goal without a fall (at the measured
// odds a change that keeps them fails it 1 time in 50), and no run passes within 0.5 m of an
// obstacle's centre.
TEST(RealServer, NoisyRunsOfExperimentFourReachTheGoalPastTheObstacles) {
  REQUIRE_REAL_SERVER();
  const auto dir = testDir();
  const auto execute = [&](int seed) {
    const Wrapper server(dir / ("seed" + std::to_string(seed)), "beamNoise = 0.01; beamAngleNoise = 2.0; ");
    const CommandResult r = runSkillforge("plan " + shipped("plan_exp4_simspark.cfg") + " --execute --json --seed " +
                                          std::to_string(seed) + server.option());
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;  // 1: executed, the goal not reached
    EXPECT_EQ(server.running(), 0);
    const nlohmann::json all = nlohmann::json::parse(r.out, nullptr, false);
    if (all.is_discarded() || !all.contains("execution")) {
      ADD_FAILURE() << "seed " << seed << ": not the JSON of an execution: " << r.out << r.err;
      return nlohmann::json{{"reached_goal", false}, {"fell", false}, {"min_obstacle_distance_m", 1.0}, {"failure", "no JSON"}};
    }
    const nlohmann::json& e = all["execution"];
    EXPECT_EQ(e["reached_goal"].get<bool>(), r.exit_code == 0) << e.dump();
    return e;
  };
  int reached = 0;
  std::string outcomes;
  for (int seed = 1; seed <= 8; seed += 2) {  // two at a time: a server per core
    auto next = std::async(std::launch::async, execute, seed + 1);
    for (const nlohmann::json& e : {execute(seed), next.get()}) {
      reached += e["reached_goal"].get<bool>() && !e["fell"].get<bool>();
      EXPECT_GT(e["min_obstacle_distance_m"].get<double>(), 0.5) << e.dump();
      outcomes += e["reached_goal"].get<bool>() ? "reached; " : "stopped (" + (e["failure"].is_string() ? e["failure"].get<std::string>() : "") + "); ";
    }
  }
  EXPECT_GE(reached, 3) << outcomes;
}

// The server is killed with SIGKILL in the middle of the kick (the trace shows how far it got):
// the simulator starts another, the experiment runs again from the start, and its result is
// the undisturbed run's, exactly.
TEST(RealServer, AKilledServerIsRestartedAndTheExperimentRepeatsExactly) {
  REQUIRE_REAL_SERVER();
  const auto dir = testDir();
  const Wrapper undisturbed_server(dir / "undisturbed"), server(dir / "killed");
  const std::string config = shipped("kicks/forward_kick_right_optimized.cfg");
  const nlohmann::json undisturbed = firstExperiment(runSkillforge("run " + config + undisturbed_server.option() + " --json"));

  const fs::path trace = dir / "trace.csv", out = dir / "out.json", err = dir / "err.txt";
  const pid_t run = ::fork();
  if (run == 0) {
    const std::string line = "'" + std::string(kSkillforgeExe) + "' run " + config + server.option() + " --json --trace " +
                             trace.string() + " > " + out.string() + " 2> " + err.string();
    ::execl("/bin/sh", "sh", "-c", line.c_str(), nullptr);
    std::_Exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  bool killed = false;
  while (!killed && std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(trace);
    const auto rows = std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
    if (rows > 150 && !server.started().empty()) killed = ::kill(server.started().front(), SIGKILL) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int status = 0;
  ::waitpid(run, &status, 0);
  ASSERT_TRUE(killed) << "the kick never got 150 cycles far";
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(err);
  const nlohmann::json rerun = nlohmann::json::parse(readFile(out)).at(0);
  EXPECT_EQ(rerun, undisturbed);
  EXPECT_EQ(server.started().size(), 3u) << "the killed one, its replacement, and the next experiment's, made ready";
  EXPECT_EQ(server.running(), 0);
  const std::string said = readFile(err);
  EXPECT_NE(said.find("the experiment runs again"), std::string::npos) << said;
  EXPECT_NE(said.find("(the server's log: " + dir.string()), std::string::npos) << said;  // kept beside the trace
}

// An optimization on two threads: each worker runs its experiments on servers of its own, side
// by side, and the log is the same run's on one worker (every experiment on a fresh server).
TEST(RealServer, TwoWorkersRunTwoServersAndTheSerialRunsLog) {
  REQUIRE_REAL_SERVER();
  const auto dir = testDir();
  const auto config = writeConfig(dir, "kick.cfg",
      "name = \"side_kick\"; seed = 3;\n"
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/side_kick_left.xml\"; };\n"
      "experiment = { numExp = 1; beamAgent = [0.0, 0.0, 0.0]; beamBall = [0.03, 0.16];\n"
      "  prepare = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; waitAfter = 2.0; };\n"
      "algorithm = { name = \"random\"; batch = 4; };\nbudget = { evaluations = 4; };\nobjectiveScript = \"" +
      std::string(kSourceDir) + "/configs/objectives/side_kick.lua\";\n");
  const Wrapper one(dir / "one"), two(dir / "two");
  const auto serial = runSkillforge("optimize " + config + one.option() + " --out " + (dir / "serial").string());
  ASSERT_EQ(serial.exit_code, 0) << serial.err << serial.out;
  const auto threaded = writeConfig(dir, "kick_threads.cfg", readFile(config) + "executor = { name = \"threads\"; threads = 2; };\n");
  const auto parallel = runSkillforge("optimize " + threaded + two.option() + " --out " + (dir / "parallel").string());
  ASSERT_EQ(parallel.exit_code, 0) << parallel.err << parallel.out;
  EXPECT_EQ(readFile(dir / "parallel" / "log.csv"), readFile(dir / "serial" / "log.csv"));
  // A fresh server for each of the 4 experiments, whichever worker ran it, and for the report.
  EXPECT_GE(one.started().size(), 4u + 2u);
  EXPECT_GE(two.started().size(), 4u + 2u);
  EXPECT_EQ(one.running() + two.running(), 0) << "a server was left running";
}

}  // namespace
}  // namespace skillforge::test
