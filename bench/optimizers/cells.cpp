#include "cells.hpp"

#include <algorithm>

#include "skillforge/random.hpp"

namespace skillforge::bench {

std::vector<Cell> allCells(const std::vector<int>& dimensions) {
  std::vector<Cell> cells;
  for (bool noisy : {false, true})
    for (bool rotated : {false, true})
      for (const std::string& f : kernel::BenchmarkProblem::functionNames())
        for (int d : dimensions) cells.push_back({f, d, rotated, noisy});
  return cells;
}

kernel::BenchmarkProblem makeInstance(const Cell& cell, std::uint64_t seed) {
  Value settings = Value::group();
  settings.set("function", Value(cell.function));
  settings.set("dimension", Value(cell.dimension));
  settings.set("lower", Value(-5.0));
  settings.set("upper", Value(5.0));
  settings.set("shift", Value(true));
  settings.set("rotate", Value(cell.rotated));
  settings.set("noiseSigma", Value(0.0));  // the benchmark adds its own, counted per run
  settings.set("instanceSeed", Value(static_cast<std::int64_t>(seed)));
  settings.set("start", Value(0.0));
  settings.set("scale", Value(kRealScaleOfWidth));  // the problem's default: a tenth of the width
  return kernel::BenchmarkProblem(settings);
}

double noiseSigma(const Cell& cell, const kernel::BenchmarkProblem& instance, std::uint64_t seed) {
  if (!cell.noisy) return 0;
  constexpr int kPoints = 1001;
  Random random(seed * 7919 + 17);
  std::vector<double> f;
  ParameterVector x(instance.space().size());
  for (int k = 0; k < kPoints; ++k) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = random.uniform(instance.space()[i].lower, instance.space()[i].upper);
    f.push_back(instance.value(x));
  }
  std::nth_element(f.begin(), f.begin() + kPoints / 2, f.end());
  return 0.01 * f[kPoints / 2];
}

}  // namespace skillforge::bench
