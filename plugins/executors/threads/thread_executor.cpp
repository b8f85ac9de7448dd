// Evaluates a batch on a pool of threads, one worker (its own simulator, its own Lua state)
// per thread. Each evaluation is seeded by its id, not by the thread that ran it, so a run
// gives the same results whatever the number of threads.
//   executor = { name = "threads"; threads = 2; };
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include <skillforge/skillforge.hpp>

namespace {
using namespace skillforge;

class ThreadExecutor final : public Executor {
 public:
  static SettingsSchema schema() {
    return {{"threads", Value(0), "worker threads (0: one per core)", 0, 1024}};
  }
  explicit ThreadExecutor(const ExecutorContext& c) {
    const auto given = static_cast<std::size_t>(c.settings.integer("threads"));
    threads_ = given > 0 ? given : std::max(1u, std::thread::hardware_concurrency());
  }

  void open(const WorkerFactory& make_worker) override {
    for (std::size_t i = 0; i < threads_; ++i) workers_.push_back(make_worker(i));
  }

  std::vector<Evaluation> evaluate(const std::vector<ParameterVector>& batch, std::uint64_t first_id) override {
    std::vector<Evaluation> out(batch.size());
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&](Worker& worker) {
      for (std::size_t k = next++; k < batch.size(); k = next++) {
        try {
          out[k] = worker.evaluate(batch[k], first_id + k);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          next = batch.size();  // the others stop after their evaluation in flight
        }
      }
    };
    const std::size_t used = std::min(workers_.size(), batch.size());
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < used; ++t) pool.emplace_back(work, std::ref(*workers_[t]));
    if (used > 0) work(*workers_[0]);  // this thread is worker 0
    for (auto& thread : pool) thread.join();
    if (error) std::rethrow_exception(error);
    return out;
  }

  void close() override { workers_.clear(); }

 private:
  std::size_t threads_ = 1;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace

SKILLFORGE_EXECUTOR_PLUGIN(ThreadExecutor, "threads", "1.0.0",
                           "Evaluates a batch on a pool of threads, one worker per thread")
