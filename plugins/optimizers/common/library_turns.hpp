// A library that drives its own loop (pagmo2's evolve(), NLopt's optimize()) as an ask/tell
// optimizer: the library runs on a thread of its own whose objective call hands the point to the
// kernel's ask() and waits for tell(). The two threads take strict turns, so a run is as
// deterministic as the library itself. Shared by the pagmo and nlopt bridges.
#pragma once

#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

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

// The library's thread and the bridge's side of the turns: what ask(), tell(), done() and the
// status of a bridge do, whatever the library. A bridge declares it as its last member, so it
// stops and joins the library's thread before the members that thread reads are destroyed.
class LibraryThread {
 public:
  // `who` names the algorithm in errors ("NLopt's bobyqa"); the library minimizes, so it sees
  // -fitness, and a failed experiment is `failed_value`, a large finite value it can rank.
  LibraryThread(std::string who, double failed_value) : who_(std::move(who)), failed_value_(failed_value) {}
  LibraryThread(const LibraryThread&) = delete;
  LibraryThread& operator=(const LibraryThread&) = delete;
  ~LibraryThread() {
    turns_.cancel();
    if (worker_.joinable()) worker_.join();
  }

  // The kernel's ask(): starts `loop` (the library's own loop, on its thread) the first time,
  // then waits for the point it wants. The loop ends the run by returning, or by a Cancelled the
  // turns throw; an std::invalid_argument from the library is the user's input, named by `who`.
  ParameterVector ask(const SearchSpace& space, std::function<void(Turns&)> loop) {
    if (!worker_.joinable()) worker_ = std::thread([this, loop = std::move(loop)] { run(loop); });
    if (!turns_.awaitRequest()) throw RuntimeError(who_ + " stopped and cannot restart");
    return clampToBounds(space, turns_.request());
  }
  void tell(double fitness) { turns_.answer(std::isfinite(fitness) ? -fitness : failed_value_); }
  bool done() const { return worker_.joinable() && !turns_.awaitRequest(); }

  // The library's thread: one more start after the first (the status shows them).
  void countRestart() {
    std::lock_guard lock(restarts_mutex_);
    ++restarts_;
  }
  int restarts() const {
    std::lock_guard lock(restarts_mutex_);
    return restarts_;
  }

 private:
  void run(const std::function<void(Turns&)>& loop) {
    try {
      loop(turns_);
      turns_.finish(nullptr);
    } catch (const Cancelled&) {
      turns_.finish(nullptr);
    } catch (const std::invalid_argument& e) {
      turns_.finish(std::make_exception_ptr(InputError(who_ + ": " + e.what())));
    } catch (...) {
      turns_.finish(std::current_exception());
    }
  }

  std::string who_;
  double failed_value_;
  mutable Turns turns_;
  std::thread worker_;
  mutable std::mutex restarts_mutex_;
  int restarts_ = 0;
};

}  // namespace skillforge::optimizers
