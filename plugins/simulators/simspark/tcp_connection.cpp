#include "tcp_connection.hpp"

#include <arpa/inet.h>
#include <algorithm>
#include <cstdint>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <skillforge/error.hpp>

namespace skillforge::simspark {

int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw RuntimeError("simspark: no socket: " + std::string(std::strerror(errno)));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof a;
  const bool bound = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                     ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size) == 0;
  const int error = errno;
  ::close(fd);
  if (!bound) throw RuntimeError("simspark: no free port on 127.0.0.1: " + std::string(std::strerror(error)));
  return ntohs(a.sin_port);
}

TcpConnection::TcpConnection(const std::string& host, int port, double connect_timeout_s, double timeout_s,
                             const std::function<void()>& between_attempts)
    : timeout_s_(timeout_s), where_(host + ":" + std::to_string(port)) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1)
    throw InputError("simspark: '" + host + "' is not an IPv4 address (e.g. 127.0.0.1)");
  // A server that is still starting refuses connections for a while: try again until the timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(connect_timeout_s);
  while (true) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw RuntimeError("simspark: no socket: " + std::string(std::strerror(errno)));
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) break;
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (std::chrono::steady_clock::now() > deadline)
      throw RuntimeError("simspark: cannot connect to " + where_ + " (" + std::strerror(error) +
                         "): is rcssserver3d running there?");
    if (between_attempts) between_attempts();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // one small message per cycle
}

TcpConnection::~TcpConnection() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpConnection::send(std::string_view payload) {
  const std::string frame = encodeFrame(payload);
  std::size_t sent = 0;
  while (sent < frame.size()) {
    const ssize_t n = ::send(fd_, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw RuntimeError("simspark: the server at " + where_ + " closed the connection (sending)");
    sent += static_cast<std::size_t>(n);
  }
}

std::string TcpConnection::receive() {
  if (auto message = receiveWithin(timeout_s_)) return *message;
  throw RuntimeError("simspark: the server at " + where_ + " said nothing for " + std::to_string(timeout_s_) +
                     " s: it hangs");
}

std::optional<std::string> TcpConnection::receiveWithin(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char buffer[65536];
  while (true) {
    if (auto message = decoder_.next()) return message;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0 && left.count() <= 0) return std::nullopt;
    if (ready <= 0) continue;
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw RuntimeError("simspark: the server at " + where_ + " closed the connection");
    decoder_.feed(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace skillforge::simspark
