// What the optimizer benchmark writes: every run (runs.csv), the median per cell and algorithm as
// Markdown tables with the targets checked (results.md), and a rank chart (results.svg).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cells.hpp"
#include "contestants.hpp"

namespace skillforge::bench {

struct RunResult {
  std::size_t cell = 0, contestant = 0;
  std::uint64_t seed = 0;
  double value = 0;  // the noise-free f at the best observed point
  std::size_t evaluations = 0;
};

struct BenchmarkReport {
  std::vector<Cell> cells;
  std::vector<Contestant> contestants;
  std::vector<RunResult> runs;
  std::size_t budget = 0, seeds = 0;
  std::string machine;  // one line: CPU, cores
  double wall_s = 0;

  // median[cell][contestant]
  std::vector<std::vector<double>> medians() const;
  // The targets, one line per miss; empty when all are met.
  std::vector<std::string> targetMisses() const;

  void writeCsv(const std::filesystem::path& file) const;
  void writeMarkdown(const std::filesystem::path& file) const;
  void writeSvg(const std::filesystem::path& file) const;
};

}  // namespace skillforge::bench
