// A protocol test server that answers like the recorded rcssserver3d did (tests/data/
// simspark-captures): on the agent port, the recorded percepts, one per "(syn)"; on the monitor
// port, one message per cycle, a full state when one was asked for, with the ball and the torso
// where the last trainer commands put them. It logs every message it receives, and it can die
// mid-experiment (--die-after N cycles, counted over all its agents), as a crashing server does.
// One agent at a time; when it leaves, the next one starts from the recording's beginning. No
// physics: the percepts are the recording's whatever the commands.
// --hang-after N stops answering instead, as a hung server does. With --once FILE it fails only if
// FILE does not exist, and makes it: the server started again after the failure works.
//   fake_simspark_server --captures DIR --log FILE [--die-after N | --hang-after N [--once FILE]]
//                        --agent-port P --server-port Q        (rcssserver3d's own port options)
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "capture_transcript.hpp"
#include "framing.hpp"
#include "sexp.hpp"

using namespace skillforge::simspark;

namespace {

std::vector<std::string> serverLines(const std::string& file) {
  std::vector<std::string> out = skillforge::test::serverMessages(file);
  if (out.empty()) {
    std::cerr << "fake_simspark_server: no server messages in " << file << '\n';
    std::exit(2);
  }
  return out;
}

int listenOn(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0) {
    std::perror("fake_simspark_server: bind/listen");
    std::exit(2);
  }
  return fd;
}

void sendFrame(int fd, const std::string& payload) {
  const std::string frame = encodeFrame(payload);
  ::send(fd, frame.data(), frame.size(), MSG_NOSIGNAL);
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

struct Client {
  int fd = -1;
  FrameDecoder decoder;
};

}  // namespace

int main(int argc, char** argv) {
  int agent_port = 3100, monitor_port = 3200, die_after = -1, hang_after = -1;
  std::string captures, log_file, once;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--agent-port") agent_port = std::stoi(value);
    else if (key == "--server-port") monitor_port = std::stoi(value);
    else if (key == "--hang-after") hang_after = std::stoi(value);
    else if (key == "--once") once = value;
    else if (key == "--captures") captures = value;
    else if (key == "--log") log_file = value;
    else if (key == "--die-after") die_after = std::stoi(value);
  }
  std::signal(SIGPIPE, SIG_IGN);
  const std::vector<std::string> percepts = serverLines(captures + "/agent_motion_300cycles.txt");
  const std::vector<std::string> monitor = serverLines(captures + "/monitor_stream.txt");
  const std::string full_template = monitor.at(8), incremental = monitor.at(9);  // a (reqfullstate) answer, an RDS
  const std::string ball_slt = "(SLT 1 0 0 0 0 1 0 0 0 0 1 0 1 0 0.0405725 1)";
  const std::string torso_slt =
      "(SLT -2.76661e-08 1 -8.26724e-10 0 -1 -2.76661e-08 4.52688e-05 0 4.52688e-05 8.27976e-10 1 0 -1.99998 0.5 0.382242 1)";
  double ball[3] = {1, 0, 0.0405725}, torso[4] = {-1.99998, 0.5, 0.382242, 90};

  if (!once.empty() && std::ifstream(once)) die_after = hang_after = -1;  // failed before: work this time
  std::ofstream log(log_file, std::ios::app);
  const int agent_listener = listenOn(agent_port), monitor_listener = listenOn(monitor_port);
  Client agent, mon;
  std::size_t next_percept = 2;  // 0 answers (scene), 1 answers (init); the cycles start at 2
  bool full_requested = false;
  int cycles = 0;

  const auto fullState = [&] {
    std::string text = full_template;
    const double t = torso[3] * M_PI / 180, c = std::cos(t), s = std::sin(t);
    const std::string new_ball = "(SLT 1 0 0 0 0 1 0 0 0 0 1 0 " + number(ball[0]) + " " + number(ball[1]) + " " +
                                 number(ball[2]) + " 1)";
    const std::string new_torso = "(SLT " + number(c) + " " + number(s) + " 0 0 " + number(-s) + " " + number(c) +
                                  " 0 0 0 0 1 0 " + number(torso[0]) + " " + number(torso[1]) + " " + number(torso[2]) + " 1)";
    text.replace(text.find(ball_slt), ball_slt.size(), new_ball);
    text.replace(text.find(torso_slt), torso_slt.size(), new_torso);
    return text;
  };
  const auto onMonitorMessage = [&](const std::string& m) {
    log << "monitor: " << m << std::endl;  // flushed: tests read the log while the server runs
    for (const SExp& e : parseMessage(m)) {
      if (e.head() == "reqfullstate") full_requested = true;
      if (e.head() == "ball")
        if (const SExp* pos = e.find("pos"))
          for (int k = 0; k < 3; ++k) ball[k] = pos->number(static_cast<std::size_t>(k + 1), "a position");
      if (e.head() == "agent")
        if (const SExp* move = e.find("move")) {
          for (int k = 0; k < 3; ++k) torso[k] = move->number(static_cast<std::size_t>(k + 1), "a position");
          torso[2] = 0.383872;  // it lands on its feet
          torso[3] = move->number(4, "an angle");
        }
    }
  };
  const auto onAgentMessage = [&](const std::string& m) {
    log << "agent: " << m << std::endl;
    if (m.rfind("(scene", 0) == 0) {
      sendFrame(agent.fd, percepts.at(0));
      return;
    }
    if (m.rfind("(init", 0) == 0) {
      sendFrame(agent.fd, percepts.at(1));
      return;
    }
    if (m.size() < 5 || m.compare(m.size() - 5, 5, "(syn)") != 0) return;
    // One cycle: the monitor's commands are read first, as the server does.
    if (mon.fd >= 0) {
      pollfd p{mon.fd, POLLIN, 0};
      char buffer[65536];
      while (::poll(&p, 1, 0) > 0) {
        const ssize_t n = ::recv(mon.fd, buffer, sizeof buffer, 0);
        if (n <= 0) break;
        mon.decoder.feed(buffer, static_cast<std::size_t>(n));
      }
      while (auto message = mon.decoder.next()) onMonitorMessage(*message);
    }
    if ((die_after >= 0 && cycles >= die_after) || (hang_after >= 0 && cycles >= hang_after)) {
      if (!once.empty()) std::ofstream(once) << "failed\n";
      std::cerr << "fake_simspark_server: " << (die_after >= 0 ? "dying" : "hanging") << " after " << cycles
                << " cycles" << std::endl;  // on its output, as a server's last words are
      if (die_after >= 0) {
        log << "dying after " << cycles << " cycles" << std::endl;
        std::_Exit(3);  // as a crash does: no goodbye
      }
      log << "hanging after " << cycles << " cycles" << std::endl;
      while (true) ::pause();  // as a hung server does: alive, silent (SIGINT ends it)
    }
    sendFrame(agent.fd, percepts.at(next_percept));
    next_percept = next_percept + 1 < percepts.size() ? next_percept + 1 : 2;
    if (mon.fd >= 0) sendFrame(mon.fd, full_requested ? fullState() : incremental);
    full_requested = false;
    ++cycles;
  };

  while (true) {
    std::vector<pollfd> fds = {{agent_listener, POLLIN, 0}, {monitor_listener, POLLIN, 0}};
    if (agent.fd >= 0) fds.push_back({agent.fd, POLLIN, 0});
    if (mon.fd >= 0) fds.push_back({mon.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) continue;
    if (fds[0].revents & POLLIN) agent.fd = ::accept(agent_listener, nullptr, nullptr);
    if (fds[1].revents & POLLIN) {
      mon.fd = ::accept(monitor_listener, nullptr, nullptr);
      sendFrame(mon.fd, fullState());  // as the server does when it accepts a monitor
    }
    for (std::size_t i = 2; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP))) continue;
      Client& client = fds[i].fd == agent.fd ? agent : mon;
      char buffer[65536];
      const ssize_t n = ::recv(client.fd, buffer, sizeof buffer, 0);
      if (n <= 0) {
        ::close(client.fd);
        client.fd = -1;
        if (&client == &agent) {  // the agent left (its robot leaves the field); the next one starts afresh
          agent.decoder = FrameDecoder{};
          next_percept = 2;
        }
        continue;
      }
      client.decoder.feed(buffer, static_cast<std::size_t>(n));
      while (client.fd >= 0) {
        auto message = client.decoder.next();
        if (!message) break;
        if (&client == &agent) onAgentMessage(*message);
        else onMonitorMessage(*message);
      }
    }
  }
}
