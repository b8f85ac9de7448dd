// The files an optimization run leaves in its run directory:
//   evaluations.csv  every evaluation, written as it arrives (nothing is lost if the run stops)
//   summary.json     what was run and the best result
//   fitness.svg      fitness over evaluations, each evaluation and the best so far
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
  std::uint64_t evaluation = 0;
  double fitness = 0;
  ParameterVector parameters;
  std::vector<std::pair<std::string, double>> data;
};

class RunRecorder {
 public:
  // Creates `run_dir`; throws InputError if it exists and is not empty (results are never
  // overwritten) or cannot be made.
  RunRecorder(std::filesystem::path run_dir, const SearchSpace& space);

  const std::filesystem::path& directory() const { return dir_; }
  void record(std::uint64_t evaluation, std::uint64_t iteration, const ParameterVector& x,
              const Evaluation& result);
  const BestSoFar& best() const { return best_; }
  std::uint64_t evaluations() const { return count_; }

  // Writes summary.json (`summary` plus the best result and counts) and fitness.svg.
  void finish(nlohmann::ordered_json summary, const std::string& chart_title);

 private:
  std::filesystem::path dir_;
  SearchSpace space_;
  std::ofstream csv_;
  std::vector<std::string> data_columns_;
  BestSoFar best_;
  std::uint64_t count_ = 0, failures_ = 0;
  std::vector<double> eval_index_, eval_fitness_, best_fitness_;
};

// Shortest text that reads back as the same double.
std::string exactNumber(double v);

}  // namespace skillforge::kernel
