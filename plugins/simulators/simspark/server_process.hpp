// One simulation server that a simspark simulator owns: rcssserver3d (or a compatible command)
// started on two free ports with a private HOME that holds its sync-mode settings, and killed
// (SIGKILL: nothing of it needs saving, and a sync-mode server whose agent has gone may ignore
// SIGINT) when it is no longer needed. It dies with the thread that started it even when
// SkillForge is killed, so no server is ever left behind (server_launcher.hpp).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

#include "server_installation.hpp"

namespace skillforge::simspark {

class ServerProcess {
 public:
  // `command` is the server's command line (its first word is `server.program`); --agent-port
  // and --server-port are appended. The private HOME's .simspark gets the settings
  // (server_installation.hpp) from `settings_dir`, or the installed ones when it is empty.
  ServerProcess(const ServerInstallation& server, const std::string& command, const std::filesystem::path& settings_dir);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int agentPort() const { return agent_port_; }
  int monitorPort() const { return monitor_port_; }
  double ageSeconds() const;
  // Throws RuntimeError (naming how it ended) when the server process is no longer running.
  void checkRunning();
  // Waits until this server listens on both its ports: another program on the machine may have
  // been given one of them too, and an agent must not join another program's server. Throws
  // RuntimeError when another program listens there, when the server exits, or after
  // timeout_s.
  void waitUntilListening(double timeout_s);
  // Copies the server's log so far into `dir` (empty: the working directory) and returns the
  // copy's path; the private HOME, with the original, goes when the server does.
  std::filesystem::path keepLog(const std::filesystem::path& dir) const;

 private:
  std::filesystem::path home_;
  int agent_port_ = 0, monitor_port_ = 0;
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace skillforge::simspark
