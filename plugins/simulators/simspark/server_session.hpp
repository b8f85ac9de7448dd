// One agent's session with a running rcssserver3d: the handshake that makes it a NAO of the left
// team in sync mode, and lock-step cycles, each returning the agent's percept and the newest full
// state of the monitor (the ground truth, every cycle).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <skillforge/world.hpp>

#include "agent_messages.hpp"
#include "monitor_state.hpp"
#include "tcp_connection.hpp"

namespace skillforge::simspark {

struct ServerEndpoint {
  std::string host = "127.0.0.1";
  int agent_port = 3100, monitor_port = 3200;
  double connect_timeout_s = 10, timeout_s = 10;
  std::function<void()> between_attempts;  // while the server refuses: may throw to give up
};

struct AgentIdentity {
  int uniform_number = 1;
  std::string team = "SkillForge";
  int robot_type = 0;
};

class ServerSession {
 public:
  // Connects the agent, then the monitor, and runs two cycles. Throws RuntimeError.
  ServerSession(const ServerEndpoint& endpoint, const AgentIdentity& agent);

  // One server cycle: these velocities and (syn); the percept; the monitor's message.
  const Percept& cycle(const JointVelocities& command);
  void sendTrainerCommand(std::string_view command) { monitor_->send(command); }

  const Percept& percept() const { return percept_; }
  // Our robot and the ball in the newest full state (none before the first).
  const std::optional<MonitorRobot>& robot() const { return robot_; }
  const std::optional<Vec3>& ball() const { return ball_; }

 private:
  void handshake();
  void readMonitor();

  AgentIdentity agent_;
  double timeout_s_;
  std::unique_ptr<TcpConnection> agent_connection_, monitor_;
  Percept percept_;
  int monitor_messages_due_ = 1;  // in the next cycle
  std::optional<MonitorRobot> robot_;
  std::optional<Vec3> ball_;
};

}  // namespace skillforge::simspark
