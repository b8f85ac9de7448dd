// The Simulator on a running rcssserver3d (SimSpark), in sync mode: one server cycle per agent
// "(syn)". The agent port carries percepts and joint velocities; the monitor port places the
// agent and the ball (trainer commands, at any play mode) and, asked for a full state every
// cycle, gives the exact ground truth. The server's own latency stays what it is: a command sent
// in reply to percept k shows in percept k+2 (captures' README), as on match day. By default each
// simulator instance (one per worker) starts a server of its own (server_process.hpp).
//   simulator = { name = "simspark"; serverSettings = "my-simspark-settings"; };
//   simulator = { name = "simspark"; server = "connect"; host = "127.0.0.1"; agentPort = 3100; monitorPort = 3200; };
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <skillforge/skillforge.hpp>

#include "agent_messages.hpp"
#include "monitor_commands.hpp"
#include "monitor_state.hpp"
#include "server_process.hpp"
#include "tcp_connection.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::simspark;

constexpr double kPi = 3.14159265358979323846;
constexpr double kBeamHeight_m = 0.4;  // the server's own beam height: the robot drops onto its feet

class SimsparkSimulator final : public Simulator {
 public:
  static SettingsSchema schema() {
    return {
        {"server", Value("start"),
         "\"start\": run a server of its own (serverCommand) for this simulator; \"connect\": use a running one at "
         "host:agentPort/monitorPort"},
        {"serverCommand", Value("rcssserver3d"), "the server to start; --agent-port and --server-port are appended"},
        {"serverSettings", Value(""),
         "a folder whose files go into the server's private ~/.simspark (spark.rb etc. with sync mode on: docs/simspark.md)"},
        {"serverRestartTime", Value(0.0), "restart a started server older than this many seconds, between experiments (0: never)", 0},
        {"host", Value("127.0.0.1"), "connect: the server's IPv4 address"},
        {"agentPort", Value(3100), "connect: rcssserver3d's agent port", 1, 65535},
        {"monitorPort", Value(3200), "connect: rcssserver3d's monitor port", 1, 65535},
        {"team", Value("SkillForge"), "the agent's team name (it plays on the left)"},
        {"uniformNumber", Value(1), "the agent's number", 1, 11},
        {"robotType", Value(0), "nao_hetero robot type (0: the NAO the Simbody backend models)", 0, 4},
        {"timeout", Value(10.0), "seconds of silence after which the server counts as hung", 0.1, 600},
        {"startTimeout", Value(20.0), "start: seconds a new server may take to accept connections", 0.1, 600},
    };
  }

  explicit SimsparkSimulator(const SimulatorContext& c)
      : team_(c.settings.text("team")), uniform_number_(static_cast<int>(c.settings.integer("uniformNumber"))),
        robot_type_(static_cast<int>(c.settings.integer("robotType"))), timeout_s_(c.settings.real("timeout")),
        start_timeout_s_(c.settings.real("startTimeout")), restart_after_s_(c.settings.real("serverRestartTime")) {
    const Value& mode = c.settings.at("server");
    if (mode.asString() == "start") {
      server_ = std::make_unique<ServerProcess>(c.settings.text("serverCommand"), besideConfig(c.settings.at("serverSettings")));
      host_ = "127.0.0.1";
    } else if (mode.asString() == "connect") {
      host_ = c.settings.text("host");
      agent_port_ = static_cast<int>(c.settings.integer("agentPort"));
      monitor_port_ = static_cast<int>(c.settings.integer("monitorPort"));
    } else {
      throw InputError(mode.where.describe() + ": simspark's server is \"start\" or \"connect\", not \"" + mode.asString() + "\"");
    }
    connect();
  }

  void reset(std::uint64_t) override {
    if (server_ && restart_after_s_ > 0 && server_->ageSeconds() > restart_after_s_) {
      server_->restart();  // between experiments: nothing to retry
      connect();
    }
    guarded([&] {
      // The servos cannot set angles: drive every joint back to 0 (gently, the server's latency
      // in mind), for at most 4 s.
      for (int k = 0; k < 200; ++k) {
        double worst = 0;
        JointVelocities v{};
        for (std::size_t j = 0; j < kJointCount; ++j) {
          const double angle = percept_.perception.joint_angle_deg[j] * kPi / 180;
          worst = std::max(worst, std::abs(percept_.perception.joint_angle_deg[j]));
          v[j] = std::clamp(-5.0 * angle, -kJointSpeedLimit_rad_s, kJointSpeedLimit_rad_s);
        }
        if (worst < 0.5) break;
        cycle(v);
      }
      cycle(JointVelocities{});
      cycle(JointVelocities{});
    });
    cycles_since_reset_ = 0;
    perception_.time_s = 0;
    previous_ball_.reset();
  }

  void beamAgent(double x_m, double y_m, double heading_deg) override {
    guarded([&] {
      // The trainer's move sets the torso's rotation to Rz(theta), whose +y is the robot's forward.
      monitor_->send(moveAgentCommand(uniform_number_, "Left", x_m, y_m, kBeamHeight_m, heading_deg - 90));
      cycle(JointVelocities{});
    });
  }

  void placeBall(const Vec3& position_m, const Vec3& velocity_m_s) override {
    guarded([&] {
      monitor_->send(ballCommand(position_m, velocity_m_s));
      cycle(JointVelocities{});
    });
    previous_ball_.reset();
  }

  const Perception& step(const JointVelocities& command) override {
    guarded([&] { cycle(command); });
    return perception_;
  }
  const Perception& perception() const override { return perception_; }
  GroundTruth groundTruth() const override { return truth_; }

 private:
  // A folder named in a config, relative to that config's folder.
  static std::filesystem::path besideConfig(const Value& value) {
    const std::filesystem::path given = value.asString();
    if (given.empty() || given.is_absolute() || value.where.file.empty()) return given;
    return std::filesystem::path(value.where.file).parent_path() / given;
  }

  // The agent first: with an agent in sync mode the server steps only on (syn), so the monitor
  // that connects next is not flooded by a free-running server. A server just started gets
  // startTimeout to accept: connecting is the readiness probe.
  void connect() {
    monitor_.reset();
    agent_.reset();
    const int agent_port = server_ ? server_->agentPort() : agent_port_;
    const int monitor_port = server_ ? server_->monitorPort() : monitor_port_;
    agent_ = std::make_unique<TcpConnection>(host_, agent_port, server_ ? start_timeout_s_ : timeout_s_, timeout_s_);
    agent_->send(sceneMessage("rsg/agent/nao/nao_hetero.rsg", robot_type_));
    receivePercept();
    agent_->send(initMessage(uniform_number_, team_) + std::string(kSyncMessage));
    receivePercept();
    monitor_ = std::make_unique<TcpConnection>(host_, monitor_port, timeout_s_, timeout_s_);
    monitor_->send(playModeCommand("PlayOn"));  // a ball command sticks only in play
    monitor_->send(kRequestFullState);
    cycle(JointVelocities{});
    cycle(JointVelocities{});
  }

  // A server of its own that crashed, hung or garbled its stream is restarted, and the
  // experiment it was in is lost: the kernel runs it again. Another's server is not ours to fix.
  template <class Body>
  void guarded(Body&& body) {
    try {
      body();
    } catch (const RuntimeError& e) {
      if (!server_) throw;
      const std::string what = e.what();
      server_->restart();
      connect();
      throw SimulatorRestarted(what + "; the server was restarted (its log: " + server_->logFile().string() + ")");
    }
  }

  // One server cycle: send the velocities and (syn), read the percept, then the monitor's
  // message. The full state of a cycle is asked for one cycle ahead, so the request is surely
  // there when the server reads its monitor commands (right after the agent's (syn)).
  void cycle(const JointVelocities& command) {
    agent_->send(effectorMessage(command) + std::string(kSyncMessage));
    receivePercept();
    if (!monitor_) return;
    readMonitor();
    monitor_->send(kRequestFullState);
  }

  void receivePercept() {
    percept_ = parsePercept(agent_->receive());
    perception_ = percept_.perception;
    // Counted, not read from (now ...): the server's clock is a float32 printed to 0.01 s and
    // jitters (captures' README).
    perception_.time_s = static_cast<double>(++cycles_since_reset_) * kAgentCycle_s;
  }

  // One message per cycle, and more at times (two in the cycle the monitor was accepted): all
  // that have come, the newest full state of them for the ground truth.
  void readMonitor() {
    std::optional<MonitorState> newest;
    for (std::optional<std::string> message = monitor_->receive(); message; message = monitor_->receiveIfReady()) {
      MonitorState state = parseMonitorMessage(*message);
      if (state.full) newest = std::move(state);  // incremental poses are quantised: not used
    }
    if (!newest) return;
    for (const MonitorRobot& robot : newest->robots) {
      if (robot.uniform_number != uniform_number_ || robot.team != "Left") continue;
      const TorsoPose torso = torsoPose(robot.torso);
      truth_.torso_position_m = torso.position_m;
      truth_.torso_heading_deg = torso.heading_deg;
      truth_.torso_up = torso.up;
      truth_.fallen = torso.up.z < 0.6 || torso.position_m.z < 0.25;
    }
    if (newest->ball_m) {
      const Vec3 b = *newest->ball_m;
      truth_.ball_velocity_m_s = previous_ball_ ? Vec3{(b.x - previous_ball_->x) / kAgentCycle_s,
                                                       (b.y - previous_ball_->y) / kAgentCycle_s,
                                                       (b.z - previous_ball_->z) / kAgentCycle_s}
                                                : Vec3{};
      previous_ball_ = b;
      truth_.ball_position_m = b;
    }
  }

  std::string team_, host_;
  int uniform_number_, robot_type_;
  double timeout_s_, start_timeout_s_, restart_after_s_;
  int agent_port_ = 0, monitor_port_ = 0;
  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<TcpConnection> agent_, monitor_;
  Percept percept_;
  Perception perception_;
  GroundTruth truth_;
  std::optional<Vec3> previous_ball_;
  std::uint64_t cycles_since_reset_ = 0;
};

}  // namespace

SKILLFORGE_SIMULATOR_PLUGIN(SimsparkSimulator, "simspark", "0.1.0",
                            "A running rcssserver3d (SimSpark) in sync mode: agent port for the NAO, monitor port for placement and ground truth")
