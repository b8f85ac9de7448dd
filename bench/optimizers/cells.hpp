// The benchmark's grid: a cell is a function in a dimension, plain (shifted) or also rotated,
// without or with noise. Each seed is its own instance (its own shift and rotation).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "optimization/benchmark_problem.hpp"

namespace skillforge::bench {

struct Cell {
  std::string function;
  int dimension = 20;
  bool rotated = false;
  bool noisy = false;

  std::string label() const {
    return function + "-" + std::to_string(dimension) + (rotated ? "-rot" : "") + (noisy ? "-noisy" : "");
  }
};

std::vector<Cell> allCells(const std::vector<int>& dimensions);

// The cell's instance for a seed: bounds [-5, 5], optimum shifted into [-2, 2]^D, start at 0.
kernel::BenchmarkProblem makeInstance(const Cell& cell, std::uint64_t seed);

// 1% of the median f over uniformly random points of the box: the noise's sigma (0 if not noisy).
double noiseSigma(const Cell& cell, const kernel::BenchmarkProblem& instance, std::uint64_t seed);

}  // namespace skillforge::bench
