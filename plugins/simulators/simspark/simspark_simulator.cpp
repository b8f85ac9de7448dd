// The Simulator on a running rcssserver3d (SimSpark), in sync mode: one server cycle per agent
// "(syn)". The agent port carries percepts and joint velocities; the monitor port places the
// agent and the ball (trainer commands, at any play mode) and, asked for a full state every
// cycle, gives the exact ground truth and every body's pose. The server's own latency stays what
// it is: a command sent in reply to percept k shows in percept k+2 (captures' README), as on
// match day.
//
// By default each simulator instance (one per worker) starts servers of its own, found from the
// rcssserver3d on PATH, with settings made from the installed ones (server_installation.hpp),
// and runs every experiment on a fresh one: a server cannot put a robot's joints back exactly,
// and only a fresh robot makes an experiment independent of what ran before (the SDK's reset()
// promise, and what makes a run repeat exactly on any number of workers). The next server is
// made ready while an experiment runs, so that costs CPU, not time.
//   simulator = { name = "simspark"; };
//   simulator = { name = "simspark"; server = "connect"; host = "127.0.0.1"; agentPort = 3100; monitorPort = 3200; };
#include <algorithm>
#include <cstdio>
#include <arpa/inet.h>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>

#include <skillforge/skillforge.hpp>

#include "monitor_commands.hpp"
#include "monitor_state.hpp"
#include "nao_model.hpp"
#include "server_installation.hpp"
#include "server_launcher.hpp"
#include "server_process.hpp"
#include "server_session.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::simspark;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBeamHeight_m = 0.4;  // the server's own beam height: the robot drops onto its feet

constexpr std::size_t monitorIndexOf(std::string_view body) {
  for (std::size_t i = 0; i < kNaoBodyCount; ++i)
    if (body == kNaoBodyOrder[i]) return i;
  return kNaoBodyCount;
}
constexpr std::size_t kLeftFoot = monitorIndexOf("lfoot"), kRightFoot = monitorIndexOf("rfoot");

// A folder named in a config, relative to that config's folder.
std::filesystem::path besideConfig(const Value& value) {
  if (value.asString().empty()) return {};
  return pathBesideConfig(value);
}

// A server and the agent's session with it; no process when connected to someone else's.
struct Server {
  std::unique_ptr<ServerProcess> process;
  std::unique_ptr<ServerSession> session;
};

class SimsparkSimulator final : public Simulator {
 public:
  static SettingsSchema schema() {
    return {
        {"server", Value("start"),
         "\"start\": run servers of its own (serverCommand) for this simulator; \"connect\": use a running one at "
         "host:agentPort/monitorPort"},
        {"reset", Value("fresh"),
         "start: \"fresh\": every experiment on a fresh server, made ready while the previous one runs (exact); "
         "\"servos\": the same server, the joints driven back to 0 (less CPU; an experiment then depends a little on "
         "the one before); connect: always \"servos\""},
        {"serverCommand", Value("rcssserver3d"),
         "the server to start (on PATH, or a path); --agent-port and --server-port are appended"},
        {"serverSettings", Value(""),
         "a folder with your own spark.rb, rcssserver3d.rb and naosoccersim.rb (relative to this config; empty: the "
         "installed ones); SkillForge turns sync mode on in copies of them (docs/simspark.md)"},
        {"serverRestartTime", Value(0.0), "reset = \"servos\": a server older than this many seconds is replaced, between experiments (0: never)", 0},
        {"host", Value("127.0.0.1"), "connect: the server's IPv4 address"},
        {"agentPort", Value(3100), "connect: rcssserver3d's agent port", 1, 65535},
        {"monitorPort", Value(3200), "connect: rcssserver3d's monitor port", 1, 65535},
        {"team", Value("SkillForge"), "the agent's team name (it plays on the left)"},
        {"uniformNumber", Value(1), "the agent's number", 1, 11},
        {"robotType", Value(0), "nao_hetero robot type (0: the NAO the Simbody backend models)", 0, 4},
        {"timeout", Value(10.0), "seconds of silence after which the server counts as hung", 0.1, 600},
        {"startTimeout", Value(20.0), "start: seconds a new server may take to accept connections", 0.1, 600},
        {"beamNoise", Value(0.0), "beam noise: position standard deviation, m (0 = off; as the simbody simulator's)", 0, 1},
        {"beamAngleNoise", Value(0.0), "beam noise: heading standard deviation, deg (0 = off)", 0, 45},
    };
  }

  // Everything a run needs, checked without starting a server.
  static void checkSettings(const Settings& s) {
    const Value& mode = s.at("server");
    const Value& reset = s.at("reset");
    if (reset.asString() != "fresh" && reset.asString() != "servos")
      throw InputError(reset.where.describe() + ": simspark's reset is \"fresh\" or \"servos\", not \"" + reset.asString() + "\"");
    if (mode.asString() == "start") {
      checkServerSettings(findServer(s.text("serverCommand")), besideConfig(s.at("serverSettings")));
    } else if (mode.asString() == "connect") {
      in_addr address{};
      if (inet_pton(AF_INET, s.text("host").c_str(), &address) != 1)
        throw InputError(s.at("host").where.describe() + ": simspark's host '" + s.text("host") +
                         "' is not an IPv4 address (e.g. 127.0.0.1)");
      if (reset.asString() == "fresh" && !reset.where.file.empty())
        throw InputError(reset.where.describe() + ": reset = \"fresh\" needs a server of its own (server = \"start\"); "
                         "a connected server is reset with \"servos\"");
    } else {
      throw InputError(mode.where.describe() + ": simspark's server is \"start\" or \"connect\", not \"" + mode.asString() + "\"");
    }
  }

  explicit SimsparkSimulator(const SimulatorContext& c)
      : restart_after_s_(c.settings.real("serverRestartTime")), beam_noise_(c.settings.real("beamNoise")),
        beam_angle_noise_(c.settings.real("beamAngleNoise")), diagnostics_dir_(c.diagnostics_dir), random_(c.seed) {
    checkSettings(c.settings);
    const Settings& s = c.settings;
    agent_.uniform_number = static_cast<int>(s.integer("uniformNumber"));
    agent_.team = s.text("team");
    agent_.robot_type = static_cast<int>(s.integer("robotType"));
    endpoint_.timeout_s = s.real("timeout");
    if (s.text("server") == "start") {
      installation_ = findServer(s.text("serverCommand"));
      command_ = s.text("serverCommand");
      settings_dir_ = besideConfig(s.at("serverSettings"));
      endpoint_.connect_timeout_s = s.real("startTimeout");
      fresh_reset_ = s.text("reset") == "fresh";
      launcher_ = std::make_unique<ServerLauncher>();
      server_ = launcher_->run([this] { return startServer(); }).get();
    } else {
      endpoint_.host = s.text("host");
      endpoint_.agent_port = static_cast<int>(s.integer("agentPort"));
      endpoint_.monitor_port = static_cast<int>(s.integer("monitorPort"));
      endpoint_.connect_timeout_s = endpoint_.timeout_s;
      server_.session = std::make_unique<ServerSession>(endpoint_, agent_);
    }
  }

  ~SimsparkSimulator() override {
    if (spare_.valid()) spare_.wait();  // its server is killed with the future's result
  }

  void reset(std::uint64_t experiment_seed) override {
    random_ = Random(experiment_seed);
    cycles_since_reset_ = 0;
    perception_.time_s = 0;
    previous_ball_.reset();
    if (fresh_reset_) {
      if (used_) replaceServer();
      used_ = false;
      perception_ = server_.session->percept().perception;
      perception_.time_s = 0;
      updateTruth();
      return;
    }
    if (launcher_ && restart_after_s_ > 0 && server_.process->ageSeconds() > restart_after_s_) replaceServer();
    guarded([&] {
      // The servos cannot set angles: drive every joint back to 0 (gently, the server's latency
      // in mind), for at most 4 s.
      for (int k = 0; k < 200; ++k) {
        double worst = 0;
        JointVelocities v{};
        for (std::size_t j = 0; j < kJointCount; ++j) {
          const double angle_deg = server_.session->percept().perception.joint_angle_deg[j];
          worst = std::max(worst, std::abs(angle_deg));
          v[j] = std::clamp(-5.0 * angle_deg * kPi / 180, -kJointSpeedLimit_rad_s, kJointSpeedLimit_rad_s);
        }
        if (worst < 0.5) break;
        cycle(v);
      }
      cycle(JointVelocities{});
      cycle(JointVelocities{});
    });
    cycles_since_reset_ = 0;
    perception_.time_s = 0;
  }

  void beamAgent(double x_m, double y_m, double heading_deg) override {
    if (beam_noise_ > 0) x_m += random_.normal(0, beam_noise_), y_m += random_.normal(0, beam_noise_);
    if (beam_angle_noise_ > 0) heading_deg += random_.normal(0, beam_angle_noise_);
    guarded([&] {
      // The trainer's move sets the torso's rotation to Rz(theta), whose +y is the robot's forward.
      server_.session->sendTrainerCommand(
          moveAgentCommand(agent_.uniform_number, "Left", x_m, y_m, kBeamHeight_m, heading_deg - 90));
      cycle(JointVelocities{});
    });
  }

  void placeBall(const Vec3& position_m, const Vec3& velocity_m_s) override {
    previous_ball_.reset();  // no velocity across the jump: the next cycle's is the ball's own
    guarded([&] {
      server_.session->sendTrainerCommand(ballCommand(position_m, velocity_m_s));
      cycle(JointVelocities{});
    });
  }

  const Perception& step(const JointVelocities& command) override {
    guarded([&] { cycle(command); });
    return perception_;
  }
  const Perception& perception() const override { return perception_; }
  GroundTruth groundTruth() const override { return truth_; }

  std::vector<BodyModel> bodyModels() const override {
    const std::vector<BodyModel> nao = nao::naoBodyModels();
    std::vector<BodyModel> out;
    for (const char* name : kNaoBodyOrder) out.push_back(nao[nao::bodyNamed(name)]);
    return out;
  }
  std::vector<Pose> bodyPoses() const override {
    std::vector<Pose> poses;
    const auto& robot = server_.session->robot();
    if (!robot || robot->bodies.size() != kNaoBodyCount) return poses;
    for (const Slt& body : robot->bodies) poses.push_back(bodyPose(body));
    return poses;
  }

 private:
  // On the launcher's thread (server_launcher.hpp). A server that does not get ready is
  // killed, its log kept, and the error says where. One whose port another program was given
  // too is started again on other ports.
  Server startServer() const {
    for (int attempt = 1;; ++attempt) {
      Server s;
      s.process = std::make_unique<ServerProcess>(installation_, command_, settings_dir_);
      ServerProcess& process = *s.process;
      try {
        process.waitUntilListening(endpoint_.connect_timeout_s);
      } catch (const RuntimeError& e) {
        if (attempt < 3 && std::string(e.what()).find("another program listens") != std::string::npos) continue;
        throw RuntimeError(e.what() + withLog(process));
      }
      ServerEndpoint endpoint = endpoint_;
      endpoint.agent_port = process.agentPort();
      endpoint.monitor_port = process.monitorPort();
      endpoint.between_attempts = [&process] { process.checkRunning(); };
      try {
        s.session = std::make_unique<ServerSession>(endpoint, agent_);
      } catch (const RuntimeError& e) {
        throw RuntimeError(e.what() + withLog(process));
      }
      return s;
    }
  }

  // The spare server if one is being made ready, else a new one; and the next spare begins.
  void replaceServer() {
    std::future<Server> next = spare_.valid() ? std::move(spare_) : launcher_->run([this] { return startServer(); });
    server_ = Server{};  // the old server goes first: two would be more memory and CPU than needed
    try {
      server_ = next.get();
    } catch (const RuntimeError& e) {  // one more try: a server may fail to start now and then
      std::fprintf(stderr, "skillforge: note: simulator 'simspark': %s; starting another\n", e.what());
      server_ = launcher_->run([this] { return startServer(); }).get();
    }
    if (fresh_reset_) spare_ = launcher_->run([this] { return startServer(); });
  }

  // " (the server's log: <copy>)" for a server of its own.
  std::string withLog(const ServerProcess& process) const {
    return " (the server's log: " + process.keepLog(diagnostics_dir_).string() + ")";
  }

  // A server of its own that crashed, hung or garbled its stream is replaced, and the
  // experiment it was in is lost: the kernel runs it again. Another's server is not ours to fix.
  template <class Body>
  void guarded(Body&& body) {
    used_ = true;
    try {
      body();
    } catch (const RuntimeError& e) {
      if (!launcher_) throw;
      const std::string what = e.what() + withLog(*server_.process);
      replaceServer();
      used_ = false;
      throw SimulatorRestarted(what + "; the server was replaced");
    }
  }

  void cycle(const JointVelocities& command) {
    perception_ = server_.session->cycle(command).perception;
    // Counted, not read from (now ...): the server's clock is a float32 printed to 0.01 s and
    // jitters (captures' README).
    perception_.time_s = static_cast<double>(++cycles_since_reset_) * kAgentCycle_s;
    updateTruth();
  }

  void updateTruth() {
    if (const auto& robot = server_.session->robot()) {
      const TorsoPose torso = torsoPose(robot->torso);
      truth_.torso_position_m = torso.position_m;
      truth_.torso_heading_deg = torso.heading_deg;
      truth_.torso_up = torso.up;
      truth_.fallen = torso.up.z < 0.6 || torso.position_m.z < 0.25;
      if (robot->bodies.size() == kNaoBodyCount) {
        truth_.left_foot_m = bodyPose(robot->bodies[kLeftFoot]).position_m;
        truth_.right_foot_m = bodyPose(robot->bodies[kRightFoot]).position_m;
      }
    }
    if (const auto& ball = server_.session->ball()) {
      const Vec3 b = *ball;
      truth_.ball_velocity_m_s = previous_ball_ ? Vec3{(b.x - previous_ball_->x) / kAgentCycle_s,
                                                       (b.y - previous_ball_->y) / kAgentCycle_s,
                                                       (b.z - previous_ball_->z) / kAgentCycle_s}
                                                : Vec3{};
      previous_ball_ = b;
      truth_.ball_position_m = b;
    }
  }

  AgentIdentity agent_;
  ServerEndpoint endpoint_;
  ServerInstallation installation_;
  std::string command_;
  std::filesystem::path settings_dir_;
  double restart_after_s_, beam_noise_, beam_angle_noise_;
  std::string diagnostics_dir_;
  Random random_;
  bool fresh_reset_ = false, used_ = false;
  Server server_;
  std::future<Server> spare_;
  Perception perception_;
  GroundTruth truth_;
  std::optional<Vec3> previous_ball_;
  std::uint64_t cycles_since_reset_ = 0;
  // Last, so it is destroyed first: its thread ends, and with it every server it started.
  std::unique_ptr<ServerLauncher> launcher_;
};

}  // namespace

SKILLFORGE_SIMULATOR_PLUGIN(SimsparkSimulator, "simspark", "0.2.0",
                            "A running rcssserver3d (SimSpark) in sync mode: agent port for the NAO, monitor port for placement and ground truth")
