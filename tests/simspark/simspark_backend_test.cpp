// The simspark simulator plugin against the protocol test server (tests/support/
// fake_simspark_server.cpp), which answers like the recorded rcssserver3d: the handshake, lock-step
// cycles, perception, placement by trainer commands with the ground truth they give, a whole
// experiment through `skillforge run`, and a server that dies mid-experiment.
#include <csignal>
#include <fstream>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "agent_messages.hpp"
#include "capture_transcript.hpp"
#include "cli_expect.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"
#include "run_command.hpp"
#include "tcp_connection.hpp"

namespace skillforge::test {
namespace {

const std::string kCaptures = std::string(kSourceDir) + "/tests/data/simspark-captures";

// The protocol test server on two free ports, for one test.
struct FakeServer {
  int agent_port = simspark::freeLoopbackPort(), monitor_port = simspark::freeLoopbackPort();
  std::filesystem::path log;
  pid_t pid = -1;

  explicit FakeServer(const std::filesystem::path& dir, int die_after = -1) : log(dir / "server.log") {
    while (monitor_port == agent_port) monitor_port = simspark::freeLoopbackPort();
    pid = ::fork();
    if (pid == 0) {
      const std::string a = std::to_string(agent_port), m = std::to_string(monitor_port), d = std::to_string(die_after);
      ::execl(kFakeSimsparkServer, kFakeSimsparkServer, "--agent-port", a.c_str(), "--server-port", m.c_str(),
              "--captures", kCaptures.c_str(), "--log", log.c_str(), "--die-after", d.c_str(), nullptr);
      std::_Exit(127);
    }
  }
  ~FakeServer() {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  std::vector<std::string> received() const {
    std::ifstream in(log);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  std::string simulatorGroup() const {
    return "simulator = { name = \"simspark\"; server = \"connect\"; agentPort = " + std::to_string(agent_port) +
           "; monitorPort = " + std::to_string(monitor_port) + "; timeout = 5.0; };\n";
  }
};

std::unique_ptr<Simulator> connect(const FakeServer& server, kernel::PluginRegistry& registry, Settings& settings) {
  Value group = Value::group();
  group.set("name", Value("simspark"));
  group.set("server", Value("connect"));
  group.set("agentPort", Value(server.agent_port));
  group.set("monitorPort", Value(server.monitor_port));
  group.set("timeout", Value(5.0));
  const auto selected = kernel::selectPlugin(registry, PluginKind::Simulator, group);
  settings = selected.settings;
  return kernel::makeSimulator(*selected.plugin, SimulatorContext{settings, 1, {}});
}

TEST(SimsparkBackend, HandshakeLockStepCyclesAndPerception) {
  const auto dir = testDir();
  FakeServer server(dir);
  kernel::PluginRegistry registry{{std::filesystem::path(kPluginDir)}};
  Settings settings;
  auto sim = connect(server, registry, settings);
  const auto recorded = serverMessages(kCaptures + "/agent_motion_300cycles.txt");
  JointVelocities command{};
  command[kJoints.size() - 3] = 0.5;  // rle4
  for (int k = 0; k < 60; ++k) {
    const Perception& p = sim->step(command);
    // Percepts 0 and 1 answer (scene) and (init), 2 the handshake's (syn) (it names the uniform
    // number); the connection's 2 cycles took 3 and 4.
    const simspark::Percept expected = simspark::parsePercept(recorded.at(static_cast<std::size_t>(5 + k)));
    ASSERT_EQ(p.joint_angle_deg, expected.perception.joint_angle_deg) << "cycle " << k;
    ASSERT_EQ(p.gyro_deg_s.z, expected.perception.gyro_deg_s.z);
  }
  const auto log = server.received();
  ASSERT_GE(log.size(), 3u);
  EXPECT_EQ(log[0], "agent: (scene rsg/agent/nao/nao_hetero.rsg 0)");
  EXPECT_EQ(log[1], "agent: (init (unum 1)(teamname SkillForge))(syn)");
  EXPECT_EQ(log[2], "agent: (syn)");  // the cycle whose percept names the uniform number
  std::size_t syncs = 0, full_state_requests = 0, play_on = 0;
  for (const std::string& line : log) {
    if (line.rfind("agent: ", 0) == 0 && line.size() > 5 && line.compare(line.size() - 5, 5, "(syn)") == 0) ++syncs;
    if (line == "monitor: (reqfullstate)") ++full_state_requests;
    if (line == "monitor: (playMode PlayOn)") ++play_on;
  }
  EXPECT_EQ(syncs, 1u + 1u + 2u + 60u);  // init, the handshake, the connection's two cycles, the steps
  EXPECT_EQ(play_on, 1u);
  EXPECT_GE(full_state_requests, 62u);  // one for every cycle, sent a cycle ahead
  EXPECT_NE(std::find(log.begin(), log.end(), "agent: " + simspark::effectorMessage(command) + "(syn)"), log.end());
}

TEST(SimsparkBackend, PlacementByTrainerCommandsShowsInTheGroundTruth) {
  const auto dir = testDir();
  FakeServer server(dir);
  kernel::PluginRegistry registry{{std::filesystem::path(kPluginDir)}};
  Settings settings;
  auto sim = connect(server, registry, settings);
  sim->beamAgent(1.5, -2.0, 30.0);
  const GroundTruth beamed = sim->groundTruth();
  EXPECT_NEAR(beamed.torso_position_m.x, 1.5, 1e-6);
  EXPECT_NEAR(beamed.torso_position_m.y, -2.0, 1e-6);
  EXPECT_NEAR(beamed.torso_heading_deg, 30.0, 1e-3);  // (move ... -60): the torso's +y is forward
  EXPECT_FALSE(beamed.fallen);
  sim->placeBall({3.0, 1.0, 0.042}, {0, 0, 0});
  const GroundTruth placed = sim->groundTruth();
  EXPECT_DOUBLE_EQ(placed.ball_position_m.x, 3.0);
  EXPECT_DOUBLE_EQ(placed.ball_position_m.y, 1.0);
  const auto log = server.received();
  EXPECT_NE(std::find(log.begin(), log.end(), "monitor: (agent (unum 1) (team Left) (move 1.5 -2 0.4 -60))"), log.end());
  EXPECT_NE(std::find(log.begin(), log.end(), "monitor: (ball (pos 3 1 0.042) (vel 0 0 0))"), log.end());
}

TEST(SimsparkBackend, AnExperimentRunsThroughTheKernel) {
  const auto dir = testDir();
  FakeServer server(dir);
  const auto config = writeConfig(dir, "run.cfg",
      "name = \"stand\";\n" + server.simulatorGroup() +
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n"
      "experiment = { beamAgent = [-1.0, 0.5, 0.0]; beamBall = [0.5, 0.0]; waitBefore = 0.2; waitAfter = 0.5; };\n");
  const auto r = runSkillforge("run " + config + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto e = nlohmann::json::parse(r.out).at(0);
  EXPECT_TRUE(e["failure"].is_null() || e["failure"] == "") << e.dump();
  EXPECT_NEAR(e["agent_initial_position_m"]["x"].get<double>(), -1.0, 1e-6);
  EXPECT_NEAR(e["ball_initial_position_m"]["x"].get<double>(), 0.5, 1e-6);  // where the trainer command put it
  EXPECT_GT(e["simulation_time_s"].get<double>(), 0.5);
}

TEST(SimsparkBackend, AServerThatDiesEndsTheExperimentWithAClearReason) {
  const auto dir = testDir();
  FakeServer server(dir, 30);
  const auto config = writeConfig(dir, "run.cfg",
      "name = \"stand\";\n" + server.simulatorGroup() +
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n"
      "experiment = { waitBefore = 1.0; waitAfter = 1.0; };\n");
  const auto r = runSkillforge("run " + config + " --json");
  EXPECT_NE(r.out.find("closed the connection"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.exit_code, 0);
}

TEST(SimsparkBackend, NoServerIsAOneLineErrorSayingWhere) {
  const auto dir = testDir();
  const int port = simspark::freeLoopbackPort();
  const auto config = writeConfig(dir, "run.cfg",
      "name = \"stand\";\nsimulator = { name = \"simspark\"; server = \"connect\"; agentPort = " + std::to_string(port) +
      "; timeout = 0.3; };\nbehaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n");
  const auto r = runSkillforge("run " + config);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("cannot connect to 127.0.0.1:" + std::to_string(port)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is rcssserver3d running"), std::string::npos) << r.err;
}

// The three settings files a started server gets, with the lines SkillForge changes (the fake
// server reads none of them; it is not installed with any).
std::filesystem::path serverSettings(const std::filesystem::path& dir) {
  const auto folder = dir / "settings";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "spark.rb") << "$agentSyncMode = false\n$serverMultiThreadedMode = true\n$monitorStep = 0.04\n";
  std::ofstream(folder / "rcssserver3d.rb") << "$enableRealTimeMode = true\n";
  std::ofstream(folder / "naosoccersim.rb") << "addSoccerVar('BeamNoiseXY',0.05)\naddSoccerVar('BeamNoiseAngle',10.0)\n";
  return folder;
}

// A server of its own, started by the simulator: it crashes (or hangs) in the middle of the
// experiment, is restarted, the experiment runs again, and no server is left behind.
std::string startedServer(const std::filesystem::path& dir, const std::string& failure) {
  return "simulator = { name = \"simspark\"; timeout = 1.0; serverSettings = \"" + serverSettings(dir).string() +
         "\"; serverCommand = \"" + std::string(kFakeSimsparkServer) + " --captures " + kCaptures + " --log " +
         (dir / "server.log").string() + " " + failure + " --once " + (dir / "failed-once").string() + "\"; };\n";
}

int serversRunning(const std::filesystem::path& log) {
  // "serve[r]" matches the server's command line but not this pgrep's own shell.
  const auto r = std::system(("pgrep -f -- 'fake_simspark_serve[r] .*--log " + log.string() + "' > /dev/null").c_str());
  return WIFEXITED(r) && WEXITSTATUS(r) == 0 ? 1 : 0;
}

class StartedServer : public ::testing::TestWithParam<std::string> {};

TEST_P(StartedServer, FailingMidExperimentIsRestartedAndTheExperimentRunAgain) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "run.cfg",
      "name = \"stand\";\n" + startedServer(dir, GetParam() + " 30") +
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n"
      "experiment = { beamBall = [0.5, 0.0]; waitBefore = 1.0; waitAfter = 0.5; };\n");
  const auto r = runSkillforge("run " + config + " --json --trace " + (dir / "trace.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto e = nlohmann::json::parse(r.out).at(0);
  EXPECT_TRUE(e["failure"].is_null() || e["failure"] == "") << e.dump();  // nothing lost: it ran again
  // The user is told, with a copy of the failed server's log beside the trace.
  const std::string marker = "(the server's log: " + dir.string() + "/simspark-server-";
  const auto at = r.err.find(marker);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the experiment runs again"), std::string::npos) << r.err;
  const std::string kept = r.err.substr(at + 19, r.err.find(')', at) - at - 19);
  EXPECT_NE(readFile(kept).find("after 30 cycles"), std::string::npos) << kept;
  EXPECT_NEAR(e["ball_initial_position_m"]["x"].get<double>(), 0.5, 1e-6);
  EXPECT_TRUE(std::filesystem::exists(dir / "failed-once"));  // it did fail once
  const std::string log = readFile(dir / "server.log");
  EXPECT_NE(log.find(GetParam() == "--die-after" ? "dying after 30 cycles" : "hanging after 30 cycles"), std::string::npos);
  EXPECT_EQ(serversRunning(dir / "server.log"), 0) << "a server was left behind";
}

INSTANTIATE_TEST_SUITE_P(Simspark, StartedServer, ::testing::Values("--die-after", "--hang-after"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param == "--die-after" ? std::string("Crashing") : std::string("Hanging");
                         });

TEST(SimsparkBackend, AServerThatIsNotInstalledIsOneLineFromCheck) {
  const auto dir = testDir();
  const auto config = writeConfig(dir, "run.cfg",
      "name = \"stand\";\nsimulator = { name = \"simspark\"; serverCommand = \"no-such-rcssserver3d\"; };\n"
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n");
  const auto r = runSkillforge("check " + config);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("no-such-rcssserver3d is not installed (not on PATH"), std::string::npos) << r.err;
}

// A run config whose simulator starts `command` (a stand-in for a server) with `extra` settings.
std::string startingConfig(const std::filesystem::path& dir, const std::string& command, const std::string& extra) {
  return writeConfig(dir, "run.cfg",
      "name = \"stand\";\nsimulator = { name = \"simspark\"; serverCommand = \"" + command + "\"; " + extra + " };\n"
      "behaviour = { file = \"" + std::string(kSourceDir) + "/behaviors/stand.xml\"; };\n");
}

TEST(SimsparkBackend, ASettingsFolderWithoutAFileIsOneLineFromCheckAndRun) {
  const auto dir = testDir();
  const auto settings = serverSettings(dir);
  std::filesystem::remove(settings / "naosoccersim.rb");
  const auto config = startingConfig(dir, kFakeSimsparkServer, "serverSettings = \"" + settings.string() + "\";");
  for (const char* command : {"check ", "run "})
    expectOneLineError(runSkillforge(command + config), 2, {"serverSettings '" + settings.string() + "' has no naosoccersim.rb"});
}

TEST(SimsparkBackend, ASettingsFileWithoutALineSkillForgeChangesIsOneLine) {
  const auto dir = testDir();
  const auto settings = serverSettings(dir);
  std::ofstream(settings / "spark.rb") << "$serverMultiThreadedMode = true\n$monitorStep = 0.04\n";
  const auto config = startingConfig(dir, kFakeSimsparkServer, "serverSettings = \"" + settings.string() + "\";");
  expectOneLineError(runSkillforge("check " + config), 2, {(settings / "spark.rb").string() + " has no $agentSyncMode line"});
}

// A server that never listens: the run fails after startTimeout, in one line that keeps its log,
// and nothing it started is left running.
TEST(SimsparkBackend, AServerThatNeverAcceptsFailsInOneLineAndLeavesNothingRunning) {
  const auto dir = testDir();
  const auto script = dir / "silent-server";
  std::ofstream(script) << "#!/bin/sh\necho listening soon\nexec sleep 61.4375\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  const auto config = startingConfig(dir, script.string(), "serverSettings = \"" + serverSettings(dir).string() + "\"; startTimeout = 1.0;");
  const auto r = runSkillforge("run " + config + " --trace " + (dir / "trace.csv").string());
  expectOneLineError(r, 1, {"the server did not listen on ports", "within 1", "(the server's log: " + dir.string() + "/simspark-server-"});
  const auto s = std::system("pgrep -f 'sleep 61.437[5]' > /dev/null");
  EXPECT_FALSE(WIFEXITED(s) && WEXITSTATUS(s) == 0) << "the server was left running";
}

TEST(SimsparkBackend, AServerThatExitsAtOnceIsSaidAtOnce) {
  const auto dir = testDir();
  const auto config = startingConfig(dir, "false", "serverSettings = \"" + serverSettings(dir).string() + "\"; startTimeout = 60.0;");
  const auto started = std::chrono::steady_clock::now();
  const auto r = runSkillforge("run " + config + " --trace " + (dir / "trace.csv").string());
  expectOneLineError(r, 1, {"the server exited with status 1", "(the server's log: " + dir.string()});
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(30)) << "it waited for startTimeout";
}

}  // namespace
}  // namespace skillforge::test
