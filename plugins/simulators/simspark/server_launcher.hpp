// One thread that starts a simulator's servers, one job after another, for as long as the
// simulator lives. A server started with PR_SET_PDEATHSIG dies with the *thread* that forked it
// (so that no server outlives SkillForge, even killed): forked from a worker thread of the
// executor, which ends after its batch, a server would be killed with it. This thread outlives
// every server it starts; and a server can be made ready here while an experiment runs.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

namespace skillforge::simspark {

class ServerLauncher {
 public:
  ServerLauncher();
  // Finishes the jobs already given, then ends the thread.
  ~ServerLauncher();
  ServerLauncher(const ServerLauncher&) = delete;
  ServerLauncher& operator=(const ServerLauncher&) = delete;

  // Runs `job` on the launcher's thread; its result (or exception) comes through the future.
  template <typename Job>
  auto run(Job job) -> std::future<decltype(job())> {
    auto task = std::make_shared<std::packaged_task<decltype(job())()>>(std::move(job));
    auto result = task->get_future();
    submit([task] { (*task)(); });
    return result;
  }

 private:
  void submit(std::function<void()> job);
  void loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace skillforge::simspark
