// One simulation server that a simspark simulator owns: rcssserver3d (or a compatible command)
// started on two free ports with a private HOME, probed by connecting (not by sleeping), and
// stopped with SIGINT, then SIGKILL. It dies with its parent even when the parent is killed, so
// no server is ever left behind.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace skillforge::simspark {

class ServerProcess {
 public:
  // `command` is the server's command line (its first word found on PATH); --agent-port and
  // --server-port are appended. The files of `settings_dir` (may be empty) are copied into the
  // private HOME's .simspark folder, where rcssserver3d looks first. Throws InputError when the
  // command is not installed.
  ServerProcess(const std::string& command, std::filesystem::path settings_dir);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  void restart();
  int agentPort() const { return agent_port_; }
  int monitorPort() const { return monitor_port_; }
  double ageSeconds() const;
  std::filesystem::path logFile() const { return home_ / "server.log"; }

 private:
  void start();
  void stop();

  std::vector<std::string> argv_;
  std::filesystem::path settings_dir_, home_;
  int agent_port_ = 0, monitor_port_ = 0;
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace skillforge::simspark
