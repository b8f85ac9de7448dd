#include "server_process.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <thread>

#include <skillforge/error.hpp>

#include "tcp_connection.hpp"

extern char** environ;  // the parent's environment, copied for the server

namespace skillforge::simspark {
namespace {

namespace fs = std::filesystem;

std::string onPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return fs::exists(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const fs::path candidate = fs::path(folder.empty() ? "." : folder) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

}  // namespace

ServerProcess::ServerProcess(const std::string& command, fs::path settings_dir) : settings_dir_(std::move(settings_dir)) {
  std::stringstream words(command);
  for (std::string word; words >> word;) argv_.push_back(word);
  if (argv_.empty()) throw InputError("simspark: serverCommand is empty");
  const std::string program = onPath(argv_[0]);
  if (program.empty())
    throw InputError("simspark: " + argv_[0] + " is not installed (not on PATH): install rcssserver3d, give its path in "
                     "serverCommand, or connect to a running server with server = \"connect\"");
  argv_[0] = program;
  if (!settings_dir_.empty() && !fs::is_directory(settings_dir_))
    throw InputError("simspark: serverSettings '" + settings_dir_.string() + "' is not a folder");
  start();
}

ServerProcess::~ServerProcess() {
  stop();
  std::error_code ec;
  fs::remove_all(home_, ec);
}

void ServerProcess::restart() {
  stop();
  start();
}

double ServerProcess::ageSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void ServerProcess::start() {
  if (home_.empty()) {
    std::string pattern = (fs::temp_directory_path() / "skillforge-simspark-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw RuntimeError("simspark: no private HOME: " + std::string(std::strerror(errno)));
    home_ = pattern;
    if (!settings_dir_.empty()) fs::copy(settings_dir_, home_ / ".simspark", fs::copy_options::recursive);
  }
  agent_port_ = freeLoopbackPort();
  do monitor_port_ = freeLoopbackPort();
  while (monitor_port_ == agent_port_);
  std::vector<std::string> args = argv_;
  for (const std::string& a : {std::string("--agent-port"), std::to_string(agent_port_), std::string("--server-port"),
                               std::to_string(monitor_port_)})
    args.push_back(a);
  // Everything the child needs is made before fork(): a worker thread may hold the allocator's
  // lock at that moment, so the child only calls async-signal-safe functions until execve.
  std::vector<char*> c_args;
  for (std::string& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  std::vector<std::string> env = {"HOME=" + home_.string()};
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "HOME=", 5) != 0) env.emplace_back(*e);
  std::vector<char*> c_env;
  for (std::string& e : env) c_env.push_back(e.data());
  c_env.push_back(nullptr);
  const std::string home = home_.string(), log_file = (home_ / "server.log").string();
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw RuntimeError("simspark: cannot start " + argv_[0] + ": " + std::strerror(errno));
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive SkillForge, even when it is killed
    if (::getppid() != parent) ::_exit(1);
    ::setpgid(0, 0);  // a Ctrl-C for SkillForge is not the server's: SkillForge stops it
    if (::chdir(home.c_str()) != 0) ::_exit(126);
    const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (log >= 0) {
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
    }
    ::execve(c_args[0], c_args.data(), c_env.data());
    ::_exit(127);
  }
  started_ = std::chrono::steady_clock::now();
}

void ServerProcess::stop() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGINT);
  for (int k = 0; k < 40; ++k) {  // 2 s to shut down cleanly
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
      pid_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

}  // namespace skillforge::simspark
