// The files an optimization run leaves in its run directory:
//   log.csv       every evaluation as its batch comes back: iteration, fitness, best so far, parameters,
//                 what each experiment measured. It is also the run's journal: `--resume`
//                 replays it (nothing is lost if the run stops)
//   inputs.json   what the results depend on (run_inputs.hpp): --resume refuses a change
//   summary.json  what was run and the best result
//   fitness.svg   fitness per iteration: each evaluation and the best so far (thesis fig. 3.7)
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skillforge/executor.hpp"
#include "skillforge/parameters.hpp"

namespace skillforge::kernel {

struct BestSoFar {
  bool any = false;
  std::uint64_t evaluation = 0, iteration = 0;
  double fitness = 0;
  ParameterVector parameters;
  Evaluation result;
};

// One evaluation read back from log.csv.
struct JournalEntry {
  std::uint64_t evaluation = 0, iteration = 0;
  ParameterVector parameters;
  Evaluation result;
  std::string line;  // as written
};

class RunRecorder {
 public:
  // A new run: creates `run_dir`; throws InputError if it exists and is not empty (results are
  // never overwritten) or cannot be made.
  RunRecorder(std::filesystem::path run_dir, const SearchSpace& space);
  // Resuming: reads the run's log.csv. Throws InputError when there is none or it does not
  // belong to this problem (other parameters).
  static RunRecorder resume(std::filesystem::path run_dir, const SearchSpace& space);

  const std::filesystem::path& directory() const { return dir_; }
  const std::vector<JournalEntry>& journal() const { return journal_; }
  // After a replay: keeps the first `count` journal entries (an unfinished iteration's are
  // dropped: it is evaluated again) and appends from there.
  void continueAfter(std::size_t count);

  // Records an evaluation; `write` false while replaying the journal.
  void record(std::uint64_t evaluation, std::uint64_t iteration, const ParameterVector& x,
              const Evaluation& result, bool write = true);
  const BestSoFar& best() const { return best_; }
  std::uint64_t evaluations() const { return count_; }
  // The fitness of evaluation 0 (the starting point), if it succeeded.
  const Evaluation* first() const { return count_ ? &first_ : nullptr; }

  // Writes summary.json (`summary` plus the best result and counts) and fitness.svg.
  void finish(nlohmann::ordered_json summary, const std::string& chart_title);

 private:
  RunRecorder() = default;
  void writeHeader(const Evaluation& result);
  void writeRow(std::uint64_t evaluation, std::uint64_t iteration, const ParameterVector& x, const Evaluation& result);

  std::filesystem::path dir_;
  SearchSpace space_;
  std::ofstream csv_;
  std::vector<std::string> data_columns_;
  std::vector<JournalEntry> journal_;
  std::string header_line_;
  BestSoFar best_;
  Evaluation first_;
  std::uint64_t count_ = 0, failures_ = 0;
  std::vector<double> eval_iteration_, eval_fitness_, best_fitness_;
};

// Shortest text that reads back as the same double.
std::string exactNumber(double v);

}  // namespace skillforge::kernel
