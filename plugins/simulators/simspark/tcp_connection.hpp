// One TCP connection to a SimSpark port, speaking length-framed messages, with a timeout on
// every wait so that a hung server is an error and not a hang.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "framing.hpp"

namespace skillforge::simspark {

// A TCP port on 127.0.0.1 that nothing listens on now (the system's choice). Throws RuntimeError.
int freeLoopbackPort();

class TcpConnection {
 public:
  // Throws RuntimeError naming host:port when nothing listens there within connect_timeout_s;
  // every later wait for a message has timeout_s. `between_attempts`, if given, runs after each
  // refused attempt and may throw to give up early (a server process that has exited).
  TcpConnection(const std::string& host, int port, double connect_timeout_s, double timeout_s,
                const std::function<void()>& between_attempts = {});
  ~TcpConnection();
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  void send(std::string_view payload);
  // The next message. Throws RuntimeError when the server closes the connection or says nothing
  // within the timeout.
  std::string receive();
  // A message if one has arrived already; never waits.
  std::optional<std::string> receiveIfReady() { return receiveWithin(0); }
  // A message if one arrives within `seconds`; nothing otherwise. Throws RuntimeError when the
  // server closes the connection.
  std::optional<std::string> receiveWithin(double seconds);
  const std::string& where() const { return where_; }

 private:
  int fd_ = -1;
  double timeout_s_;
  std::string where_;  // "127.0.0.1:3100"
  FrameDecoder decoder_;
};

}  // namespace skillforge::simspark
