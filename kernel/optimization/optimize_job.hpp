// `skillforge optimize`: one optimization run, from a config to a run directory.
//
// Construction reads and checks the whole config and creates every plugin it names, so that
// `skillforge check` and the start of `optimize` find the same bad input before any work.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"
#include "optimization/optimization_problem.hpp"
#include "optimization/run_inputs.hpp"
#include "optimization/run_recorder.hpp"
#include "skillforge/executor.hpp"
#include "skillforge/optimizer.hpp"

namespace skillforge::kernel {

struct OptimizeOverrides {
  std::optional<std::uint64_t> seed;  // --seed
  std::optional<std::uint64_t> evaluations;  // --budget N: budget.evaluations, and a resume may change it
  ExperimentOverrides experiment;     // --simulator FILE, --behaviour FILE (the previous stage's best.xml)
};

struct RunOptions {
  bool resume = false;        // continue the run in run_dir from its log
  bool progress_bar = false;  // redraw one progress line (a terminal)
  const std::atomic<bool>* stop = nullptr;
};

struct OptimizeOutcome {
  std::filesystem::path run_dir;
  std::uint64_t evaluations = 0;
  bool found_any = false;
  double best_fitness = 0;
  std::string stop_reason;
  bool controller = true;  // false on an MPI worker rank, which only served evaluations
};

class OptimizeJob {
 public:
  // The settings an optimize config may have at its top level.
  static SettingsSchema schema();

  // Throws InputError for anything wrong in the config or its plugins.
  OptimizeJob(const std::filesystem::path& config_file, PluginRegistry& registry,
              const OptimizeOverrides& overrides);
  ~OptimizeJob();

  std::uint64_t seed() const { return seed_; }
  const std::string& name() const { return name_; }
  // <output>/<name>/seed<seed>-<UTC time>
  std::filesystem::path defaultRunDirectory() const;

  // Runs to the budget (or until the optimizer is done, or `stop` is set) and leaves its files
  // in run_dir. On an error the files so far are kept and the summary says why it stopped;
  // the error is then rethrown.
  OptimizeOutcome run(const std::filesystem::path& run_dir, std::ostream& log, const RunOptions& options = {});

 private:
  std::vector<Evaluation> evaluateBatch(const std::vector<ParameterVector>& batch, std::uint64_t first_id);
  nlohmann::ordered_json validate(const ParameterVector& start, const ParameterVector& best, std::ostream& log);
  // report.html, with the initial and the best behaviour's first experiment replayed. A report
  // that cannot be made is a note in the log: the run's results are already saved.
  void writeReport(const std::filesystem::path& run_dir, const BestSoFar& best, std::ostream& log) const;
  void checkRepetitions(std::ostream& log);

  std::filesystem::path config_file_;
  std::string name_;
  std::uint64_t seed_ = 0;
  std::string output_;
  std::uint64_t max_evaluations_ = 0, max_iterations_ = 0;
  std::unique_ptr<OptimizationProblem> problem_;
  SelectedPlugin algorithm_, executor_;
  std::unique_ptr<Optimizer> optimizer_;
  std::unique_ptr<Executor> executor_instance_;
  int repetitions_ = 1;  // work items per candidate (numExp)
  std::uint64_t validation_experiments_ = 0;
  std::string repetitions_note_;
  RunInputs inputs_;  // what the results depend on (inputs.json; --resume checks it)
  bool budget_given_ = false;  // --budget: a resume may have another budget than the run began with
};

}  // namespace skillforge::kernel
