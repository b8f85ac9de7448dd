// What an optimization optimizes: a benchmark function, or a behaviour scored by experiments.
// A candidate is evaluated by `repetitions()` work items (numExp experiments), which the
// executor may run in parallel; the candidate scores their mean.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "experiment/experiment_setup.hpp"
#include "experiment/objective.hpp"
#include "optimization/benchmark_problem.hpp"
#include "report/replay.hpp"
#include "skillforge/executor.hpp"

namespace skillforge::kernel {

class OptimizationProblem {
 public:
  virtual ~OptimizationProblem() = default;
  virtual const SearchSpace& space() const = 0;
  virtual int repetitions() const { return 1; }
  // Where its workers may leave what a user needs to debug a failure (a crashed server's log).
  virtual void setRunDirectory(const std::filesystem::path&) {}
  // A worker evaluates one work item; its id seeds whatever is random in it.
  virtual std::unique_ptr<Worker> makeWorker(std::size_t index) const = 0;
  // What it is, for summary.json.
  virtual nlohmann::ordered_json describe() const = 0;
  // Leaves the best candidate in the run directory in a form a user can load (best.xml).
  virtual void saveBest(const ParameterVector&, const std::filesystem::path&) const {}
  // The summary's numbers about the best candidate, from its combined evaluation.
  virtual nlohmann::ordered_json summarizeBest(const Evaluation&) const { return nullptr; }
  // A replay of work item `item` run again with x (the same seed, so the same experiment), for
  // the run's report; nothing where there is nothing to watch.
  virtual std::optional<Replay> replayOf(const ParameterVector&, std::uint64_t /*item*/, const std::string& /*title*/) const {
    return std::nullopt;
  }
};

// One evaluation from a candidate's repetitions: the mean fitness (and its spread), the mean of
// every datum, and each repetition's data as exp<k>.<name>. Failed if any repetition failed.
Evaluation combineRepetitions(const std::vector<Evaluation>& repetitions);

class BenchmarkOptimization final : public OptimizationProblem {
 public:
  BenchmarkOptimization(const Settings& problem, std::uint64_t noise_seed);
  const SearchSpace& space() const override { return problem_.space(); }
  std::unique_ptr<Worker> makeWorker(std::size_t) const override;
  nlohmann::ordered_json describe() const override;

 private:
  BenchmarkProblem problem_;
  std::uint64_t noise_seed_;
};

class BehaviourOptimization final : public OptimizationProblem {
 public:
  BehaviourOptimization(std::unique_ptr<ExperimentSetup> setup, ObjectiveFactory objective,
                        std::uint64_t noise_seed);
  const SearchSpace& space() const override { return setup_->behaviour().parameters(); }
  int repetitions() const override { return repetitions_; }
  // numExp repetitions that would be identical (no noise at all) are run once.
  void runOnce() { repetitions_ = 1; }
  void setRunDirectory(const std::filesystem::path& dir) override { setup_->setDiagnosticsDir(dir); }
  std::unique_ptr<Worker> makeWorker(std::size_t) const override;
  nlohmann::ordered_json describe() const override;
  void saveBest(const ParameterVector& best, const std::filesystem::path& run_dir) const override;
  nlohmann::ordered_json summarizeBest(const Evaluation& best) const override;
  std::optional<Replay> replayOf(const ParameterVector& x, std::uint64_t item, const std::string& title) const override;
  const ExperimentSetup& setup() const { return *setup_; }

 private:
  std::unique_ptr<ExperimentSetup> setup_;
  mutable std::unique_ptr<Simulator> replay_simulator_;  // one for every replay (a server is slow to start)
  ObjectiveFactory objective_;
  std::uint64_t noise_seed_;
  int repetitions_;
};

}  // namespace skillforge::kernel
