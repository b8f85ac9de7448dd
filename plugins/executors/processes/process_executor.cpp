// Evaluates each candidate of a batch in a child process (fork), up to `processes` at a time, so
// that a plugin that crashes (a segfault, an abort) or hangs fails that evaluation only: it is
// scored as failed, named with the signal and the crash report the child printed, and the run
// goes on. The workers are made once, in this process; each child starts from a copy of one and
// leaves it untouched, and each evaluation is seeded by its id, so a run gives the serial run's
// log when nothing crashes. For the embedded simulators: a simulator that holds a connection (the
// official server's) must not be shared with children.
//   executor = { name = "processes"; processes = 2; timeout = 600.0; };
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <skillforge/skillforge.hpp>

#include "evaluation_message.hpp"

namespace {
using namespace skillforge;

struct Child {
  pid_t pid = -1;
  std::size_t item = 0, worker = 0;
  int result_fd = -1, error_fd = -1;
  std::vector<char> result;
  std::string errors;
  std::chrono::steady_clock::time_point started;
};

// Reads what is there (the descriptor does not block); false at the end of the stream.
bool drain(int fd, std::vector<char>& into) {
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) { into.insert(into.end(), buffer, buffer + n); continue; }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return true;
    return false;  // the end, or an error: nothing more will come
  }
}

class ProcessExecutor final : public Executor {
 public:
  static SettingsSchema schema() {
    return {{"processes", Value(0), "child processes at a time (0: one per core)", 0, 1024},
            {"timeout", Value(600.0), "seconds an evaluation may take before its child is killed (a hang)", 0.1, 1e6}};
  }
  explicit ProcessExecutor(const ExecutorContext& c) : timeout_s_(c.settings.real("timeout")) {
    const auto given = static_cast<std::size_t>(c.settings.integer("processes"));
    processes_ = given > 0 ? given : std::max(1u, std::thread::hardware_concurrency());
  }

  void open(const WorkerFactory& make_worker) override {
    for (std::size_t i = 0; i < processes_; ++i) workers_.push_back(make_worker(i));
  }

  std::vector<Evaluation> evaluate(const std::vector<ParameterVector>& batch, std::uint64_t first_id) override {
    std::vector<Evaluation> out(batch.size());
    std::vector<Child> running;
    std::vector<bool> worker_busy(workers_.size(), false);
    std::size_t next = 0;
    while (next < batch.size() || !running.empty()) {
      while (next < batch.size() && running.size() < workers_.size()) {
        const std::size_t w = static_cast<std::size_t>(std::find(worker_busy.begin(), worker_busy.end(), false) - worker_busy.begin());
        running.push_back(start(batch[next], first_id + next, next, w));
        worker_busy[w] = true;
        ++next;
      }
      std::vector<pollfd> fds;
      for (const Child& c : running) {
        if (c.result_fd >= 0) fds.push_back({c.result_fd, POLLIN, 0});
        if (c.error_fd >= 0) fds.push_back({c.error_fd, POLLIN, 0});
      }
      if (!fds.empty()) ::poll(fds.data(), fds.size(), 100);
      for (auto it = running.begin(); it != running.end();) {
        Child& c = *it;
        std::vector<char> errors;
        if (c.result_fd >= 0 && !drain(c.result_fd, c.result)) ::close(c.result_fd), c.result_fd = -1;
        if (c.error_fd >= 0 && !drain(c.error_fd, errors)) ::close(c.error_fd), c.error_fd = -1;
        c.errors.append(errors.begin(), errors.end());
        const bool late = std::chrono::steady_clock::now() - c.started > std::chrono::duration<double>(timeout_s_);
        if (late) ::kill(c.pid, SIGKILL);
        if (!late && (c.result_fd >= 0 || c.error_fd >= 0)) {  // still running
          ++it;
          continue;
        }
        int status = 0;
        ::waitpid(c.pid, &status, 0);
        if (c.result_fd >= 0) ::close(c.result_fd);
        if (c.error_fd >= 0) ::close(c.error_fd);
        out[c.item] = finish(c, status, late);
        worker_busy[c.worker] = false;
        it = running.erase(it);
      }
    }
    return out;
  }

  void close() override { workers_.clear(); }

 private:
  Child start(const ParameterVector& x, std::uint64_t id, std::size_t item, std::size_t worker) {
    int result_pipe[2], error_pipe[2];
    if (::pipe(result_pipe) != 0 || ::pipe(error_pipe) != 0)
      throw RuntimeError(std::string("processes executor: cannot make a pipe: ") + std::strerror(errno));
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw RuntimeError(std::string("processes executor: cannot fork: ") + std::strerror(errno));
    if (pid == 0) {  // the child: evaluate, write the result, leave without running any destructor
      ::close(result_pipe[0]);
      ::close(error_pipe[0]);
      ::dup2(error_pipe[1], STDERR_FILENO);
      Evaluation e;
      try {
        e = workers_[worker]->evaluate(x, id);
      } catch (const std::exception& error) {
        e.failure = error.what();
      }
      const std::vector<char> bytes = wire::packEvaluation(e);
      for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(result_pipe[1], bytes.data() + done, bytes.size() - done);
        if (n <= 0) ::_exit(3);
        done += static_cast<std::size_t>(n);
      }
      ::_exit(0);
    }
    ::close(result_pipe[1]);
    ::close(error_pipe[1]);
    ::fcntl(result_pipe[0], F_SETFL, O_NONBLOCK);
    ::fcntl(error_pipe[0], F_SETFL, O_NONBLOCK);
    Child c;
    c.pid = pid;
    c.item = item;
    c.worker = worker;
    c.result_fd = result_pipe[0];
    c.error_fd = error_pipe[0];
    c.started = std::chrono::steady_clock::now();
    return c;
  }

  // The child's result, or why there is none.
  Evaluation finish(const Child& c, int status, bool late) const {
    // What the child printed goes on to this process's stderr, but for a crash report, which
    // becomes the failure.
    std::string report;
    std::size_t begin = 0;
    while (begin < c.errors.size()) {
      const std::size_t end = std::min(c.errors.find('\n', begin), c.errors.size());
      const std::string line = c.errors.substr(begin, end - begin);
      if (line.rfind("skillforge: crashed: ", 0) == 0) report = line.substr(std::strlen("skillforge: crashed: "));
      else if (!line.empty()) std::fprintf(stderr, "%s\n", line.c_str());
      begin = end + 1;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !c.result.empty()) return wire::unpackEvaluation(c.result);
    Evaluation failed;
    if (late)
      failed.failure = "the evaluation took longer than the processes executor's timeout of " + std::to_string(timeout_s_) +
                       " s: its process was killed (a hang?)";
    else if (WIFSIGNALED(status))
      failed.failure = "the evaluation's process died of signal " + std::to_string(WTERMSIG(status)) + " (" +
                       (report.empty() ? std::string(::strsignal(WTERMSIG(status))) : report.substr(0, report.find(';'))) + ")";
    else
      failed.failure = "the evaluation's process ended with exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                       " and no result";
    return failed;
  }

  std::size_t processes_ = 1;
  double timeout_s_ = 600;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace

SKILLFORGE_EXECUTOR_PLUGIN(ProcessExecutor, "processes", "1.0.0",
                           "Evaluates each candidate in a child process: a crash or a hang fails that evaluation only")
