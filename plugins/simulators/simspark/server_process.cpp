#include "server_process.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <set>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <thread>

#include <skillforge/error.hpp>

#include "tcp_connection.hpp"

extern char** environ;  // the parent's environment, copied for the server

namespace skillforge::simspark {
namespace fs = std::filesystem;
namespace {

// The ports this process's servers have been given. The system hands out a free port, but a
// server binds it only a tenth of a second later: two servers started side by side (workers,
// and the spare each prepares) could be given the same one, and an agent would then join the
// other's server.
std::mutex ports_mutex;
std::set<int> ports_taken;

int takeFreePort() {
  const std::lock_guard<std::mutex> lock(ports_mutex);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int port = freeLoopbackPort();
    if (ports_taken.insert(port).second) return port;
  }
  throw RuntimeError("simspark: no free port on 127.0.0.1 that no other server of this run was given");
}

void releasePort(int port) {
  const std::lock_guard<std::mutex> lock(ports_mutex);
  ports_taken.erase(port);
}

// The inodes of the sockets listening on `port`, from the kernel's tables.
std::set<std::string> listeningSockets(int port) {
  std::set<std::string> inodes;
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
      fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode;
      const std::size_t colon = local.rfind(':');
      if (state != "0A" || colon == std::string::npos) continue;  // 0A: LISTEN
      if (std::stoi(local.substr(colon + 1), nullptr, 16) == port) inodes.insert(inode);
    }
  }
  return inodes;
}

// The inodes of the sockets process `pid` holds.
std::set<std::string> socketsOf(pid_t pid) {
  std::set<std::string> inodes;
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  return inodes;
}

}  // namespace

ServerProcess::ServerProcess(const ServerInstallation& server, const std::string& command, const fs::path& settings_dir) {
  std::string pattern = (fs::temp_directory_path() / "skillforge-simspark-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw RuntimeError("simspark: no private HOME: " + std::string(std::strerror(errno)));
  home_ = pattern;
  try {
    writeServerSettings(server, settings_dir, home_ / ".simspark");
    agent_port_ = takeFreePort();
    monitor_port_ = takeFreePort();
  } catch (...) {
    releasePort(agent_port_);
    std::error_code ec;
    fs::remove_all(home_, ec);  // nothing half-made is left
    throw;
  }
  std::vector<std::string> args;
  std::stringstream words(command);
  for (std::string word; words >> word;) args.push_back(word);
  args.at(0) = server.program.string();
  for (const std::string& a : {std::string("--agent-port"), std::to_string(agent_port_), std::string("--server-port"),
                               std::to_string(monitor_port_)})
    args.push_back(a);
  // Everything the child needs is made before fork(): another thread may hold the allocator's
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
  if (pid_ < 0) {
    const std::string why = std::strerror(errno);
    releasePort(agent_port_);
    releasePort(monitor_port_);
    std::error_code ec;
    fs::remove_all(home_, ec);
    throw RuntimeError("simspark: cannot start " + args[0] + ": " + why);
  }
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the thread that started it, nor SkillForge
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

ServerProcess::~ServerProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  releasePort(agent_port_);
  releasePort(monitor_port_);
  std::error_code ec;
  fs::remove_all(home_, ec);
}

double ServerProcess::ageSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void ServerProcess::checkRunning() {
  if (pid_ <= 0) throw RuntimeError("simspark: the server is not running");
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) != pid_) return;
  pid_ = -1;
  std::string how = WIFEXITED(status)     ? "exited with status " + std::to_string(WEXITSTATUS(status))
                    : WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                          : "stopped";
  throw RuntimeError("simspark: the server " + how);
}

void ServerProcess::waitUntilListening(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    checkRunning();
    // The listening sockets first, then ours: a socket the server opens in between is then
    // not yet seen, rather than seen as another program's.
    const std::set<std::string> listening_agent = listeningSockets(agent_port_), listening_monitor = listeningSockets(monitor_port_);
    const std::set<std::string> mine = socketsOf(pid_);
    bool ready = true;
    for (const int port : {agent_port_, monitor_port_}) {
      const std::set<std::string>& listening = port == agent_port_ ? listening_agent : listening_monitor;
      bool ours = false;
      for (const std::string& inode : listening) ours = ours || mine.count(inode) > 0;
      if (!ours && !listening.empty())
        throw RuntimeError("simspark: another program listens on port " + std::to_string(port) +
                           ", given to this server too");
      ready = ready && ours;
    }
    if (ready) return;
    if (std::chrono::steady_clock::now() > deadline)
      throw RuntimeError("simspark: the server did not listen on ports " + std::to_string(agent_port_) + " and " +
                         std::to_string(monitor_port_) + " within " + std::to_string(timeout_s) + " s");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

fs::path ServerProcess::keepLog(const fs::path& dir) const {
  static std::atomic<int> kept{0};  // several logs of one run each get a name of their own
  const fs::path folder = dir.empty() ? fs::current_path() : dir;
  std::error_code ec;
  fs::create_directories(folder, ec);
  const fs::path copy = folder / ("simspark-server-" + std::to_string(::getpid()) + "-" + std::to_string(++kept) + ".log");
  fs::copy_file(home_ / "server.log", copy, fs::copy_options::overwrite_existing, ec);
  if (ec) return home_ / "server.log";  // not copied: the original, while it lasts
  return copy;
}

}  // namespace skillforge::simspark
