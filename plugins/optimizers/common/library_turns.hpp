// A library that drives its own loop (pagmo2's evolve(), NLopt's optimize()) as an ask/tell
// optimizer: the library runs on a thread of its own whose objective call hands the point to the
// kernel's ask() and waits for tell(). The two threads take strict turns, so a run is as
// deterministic as the library itself. Shared by the pagmo and nlopt bridges.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>

#include <skillforge/skillforge.hpp>

namespace skillforge::optimizers {

// Thrown inside the library's loop (from its objective call) to unwind it when the kernel is
// finished with the optimizer.
struct Cancelled {};

// The hand-over between the library's thread and the kernel's.
class Turns {
 public:
  // The library's thread: offer x, wait for its fitness.
  double evaluate(const ParameterVector& x) {
    std::unique_lock lock(mutex_);
    if (cancelled_) throw Cancelled{};
    request_ = x;
    has_request_ = true;
    changed_.notify_all();
    changed_.wait(lock, [&] { return has_answer_ || cancelled_; });
    if (cancelled_) throw Cancelled{};
    has_answer_ = false;
    ++evaluations_;
    return answer_;
  }
  // The library's thread, on its way out.
  void finish(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    error_ = error;
    finished_ = true;
    changed_.notify_all();
  }

  // The kernel's thread: wait until the library wants a point, or has stopped. Rethrows the library's error.
  // Returns false when the library has nothing more to evaluate.
  bool awaitRequest() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return has_request_ || finished_; });
    if (error_) std::rethrow_exception(error_);
    return has_request_;
  }
  const ParameterVector& request() const { return request_; }
  void answer(double library_value) {
    std::lock_guard lock(mutex_);
    has_request_ = false;
    answer_ = library_value;
    has_answer_ = true;
    changed_.notify_all();
  }
  void cancel() {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
    changed_.notify_all();
  }
  bool cancelled() const {
    std::lock_guard lock(mutex_);
    return cancelled_;
  }
  std::size_t evaluations() const {
    std::lock_guard lock(mutex_);
    return evaluations_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  ParameterVector request_;
  double answer_ = 0;
  bool has_request_ = false, has_answer_ = false, cancelled_ = false, finished_ = false;
  std::exception_ptr error_;
  std::size_t evaluations_ = 0;
};

}  // namespace skillforge::optimizers
