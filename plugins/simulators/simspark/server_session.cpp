#include "server_session.hpp"

#include <chrono>
#include <utility>

#include <skillforge/error.hpp>

#include "monitor_commands.hpp"

namespace skillforge::simspark {
namespace {

constexpr double kSynInterval_s = 0.02;  // while the server builds the robot
constexpr double kQuiet_s = 0.05;        // after it: long enough for a cycle a late (syn) started

}  // namespace

ServerSession::ServerSession(const ServerEndpoint& endpoint, const AgentIdentity& agent)
    : agent_(agent), timeout_s_(endpoint.timeout_s) {
  // The agent first: with an agent in sync mode the server steps only on (syn), so the monitor
  // that connects next is not flooded by a free-running server.
  agent_connection_ = std::make_unique<TcpConnection>(endpoint.host, endpoint.agent_port, endpoint.connect_timeout_s,
                                                      endpoint.timeout_s, endpoint.between_attempts);
  handshake();
  monitor_ = std::make_unique<TcpConnection>(endpoint.host, endpoint.monitor_port, endpoint.timeout_s, endpoint.timeout_s);
  monitor_->send(playModeCommand("PlayOn"));  // a ball command sticks only in play
  monitor_->send(kRequestFullState);
  monitor_messages_due_ = 2;  // the server accepts the monitor in the next cycle: a full state, then the cycle's
  cycle(JointVelocities{});
  cycle(JointVelocities{});
}

// rcssserver3d answers the (scene) only in a cycle, and runs one only on a (syn) that comes after
// it has built the robot: a (syn) before that is dropped, and the server sleeps a second in its
// read each time it finds nothing (2 s for the first percept). A (syn) every 20 ms until the
// first percept cuts that to the time the robot takes to build (0.2-0.3 s here). Any of those
// (syn)s may still start a cycle after the first percept: they are waited for and dropped. Then
// the init, and one cycle more: the percept of the cycle after the init's names the uniform
// number, and counting the percepts before it tells whether one more is still on its way.
void ServerSession::handshake() {
  TcpConnection& agent = *agent_connection_;
  agent.send(sceneMessage("rsg/agent/nao/nao_hetero.rsg", agent_.robot_type));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s_);
  while (!agent.receiveWithin(kSynInterval_s)) {
    if (std::chrono::steady_clock::now() > deadline)
      throw RuntimeError("simspark: the server at " + agent.where() + " did not answer the agent's (scene) within " +
                         std::to_string(timeout_s_) + " s: it hangs");
    agent.send(kSyncMessage);
  }
  while (agent.receiveWithin(kQuiet_s)) {
  }
  agent.send(initMessage(agent_.uniform_number, agent_.team) + std::string(kSyncMessage));
  int without_number = 0;
  while (true) {
    percept_ = parsePercept(agent.receive());
    if (percept_.uniform_number != 0) break;
    ++without_number;
    agent.send(kSyncMessage);
  }
  for (int late = 1; late < without_number; ++late) percept_ = parsePercept(agent.receive());
}

// The full state of a cycle is asked for one cycle ahead, so the request is surely there when
// the server reads its monitor commands (right after the agent's (syn)).
const Percept& ServerSession::cycle(const JointVelocities& command) {
  agent_connection_->send(effectorMessage(command) + std::string(kSyncMessage));
  percept_ = parsePercept(agent_connection_->receive());
  readMonitor();
  monitor_->send(kRequestFullState);
  return percept_;
}

// The monitor sends one message at the end of every cycle, and one more when it accepts the
// monitor: exactly those are read, waiting for each. Reading "all that have come" instead left
// the accept cycle's second message to the next cycle now and then, and from then on every
// trainer command raced the server's read of it (a ball placed a cycle late, 1 run in 5). A
// message older than the percept (game time: the monitor's is the percept's + 0.02 in play) is
// still one behind: the next is read too.
void ServerSession::readMonitor() {
  std::optional<MonitorState> newest;
  for (int due = std::exchange(monitor_messages_due_, 1); due > 0; --due) {
    MonitorState state = parseMonitorMessage(monitor_->receive());
    if (percept_.game_time_s > 0 && state.game_time_s < percept_.game_time_s + 0.01) ++due;
    if (state.full) newest = std::move(state);  // incremental poses are quantised: not used
  }
  if (!newest) return;
  for (MonitorRobot& robot : newest->robots)
    if (robot.uniform_number == agent_.uniform_number && robot.team == "Left") robot_ = std::move(robot);
  if (newest->ball_m) ball_ = newest->ball_m;
}

}  // namespace skillforge::simspark
