// Evaluates batches of candidates: serially, on a thread pool (one worker per thread), or on
// MPI ranks. A worker owns what one evaluation needs (its own simulator, its own Lua state).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "skillforge/parameters.hpp"
#include "skillforge/settings.hpp"
#include "skillforge/version.hpp"

namespace skillforge {

struct Evaluation {
  double fitness = 0;
  std::string failure;  // empty: the experiment ran; otherwise why it failed (fitness ignored)
  bool stop_run = false;  // the failure is bad input (an objective script's error): log it, stop
  double simulated_time_s = 0;  // the simulated time its experiments took (0: nothing simulated)
  std::vector<std::pair<std::string, double>> data;  // what the experiment measured, for logs
};

class SKILLFORGE_EXPORT Worker {
 public:
  virtual ~Worker() = default;
  // `evaluation_id` numbers the run's evaluations from 0: whatever is random in an evaluation
  // (sensor noise, a noisy objective) is seeded from it, so the result does not depend on
  // which worker ran it. Throws InputError for bad input found while evaluating (a Lua error):
  // the run stops.
  virtual Evaluation evaluate(const ParameterVector& candidate, std::uint64_t evaluation_id) = 0;
};

using WorkerFactory = std::function<std::unique_ptr<Worker>(std::size_t worker_index)>;

struct ExecutorContext {
  const Settings& settings;
};

class SKILLFORGE_EXPORT Executor {
 public:
  virtual ~Executor() = default;
  // Creates the workers. Called once, before evaluate().
  virtual void open(const WorkerFactory& make_worker) = 0;
  // False on processes that only serve evaluations (MPI ranks other than 0): after open()
  // returns there, the process has served its share and must exit.
  virtual bool isController() const { return true; }
  // The evaluations of `batch`, in its order. Deterministic: the result never depends on
  // which worker ran which candidate.
  // batch[i] is evaluation first_id + i.
  virtual std::vector<Evaluation> evaluate(const std::vector<ParameterVector>& batch,
                                           std::uint64_t first_id) = 0;
  virtual void close() {}
};

}  // namespace skillforge
