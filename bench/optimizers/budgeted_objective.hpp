// One benchmark run's objective: it counts evaluations and refuses the one past the budget, adds
// the cell's noise, and remembers the noise-free value at the best point it observed, which is
// what the benchmark reports (an algorithm is judged by the point it would return, not by luck).
#pragma once

#include <cstdint>
#include <limits>

#include "optimization/benchmark_problem.hpp"
#include "skillforge/random.hpp"

namespace skillforge::bench {

// Thrown by an evaluation past the budget; each contestant's loop ends on it.
struct BudgetSpent {};

class BudgetedObjective {
 public:
  BudgetedObjective(const kernel::BenchmarkProblem& problem, double noise_sigma, std::size_t budget,
                    std::uint64_t noise_seed)
      : problem_(problem), noise_sigma_(noise_sigma), budget_(budget), noise_(noise_seed) {}

  // f(x) plus noise, to be minimized.
  double operator()(const ParameterVector& x) {
    if (used_ >= budget_) throw BudgetSpent{};
    ++used_;
    const double f = problem_.value(x);
    const double observed = noise_sigma_ > 0 ? f + noise_.normal(0, noise_sigma_) : f;
    if (observed < best_observed_) {
      best_observed_ = observed;
      true_value_at_best_ = f;
    }
    return observed;
  }

  std::size_t used() const { return used_; }
  std::size_t remaining() const { return budget_ - used_; }
  bool spent() const { return used_ >= budget_; }
  double result() const { return true_value_at_best_; }

 private:
  const kernel::BenchmarkProblem& problem_;
  double noise_sigma_;
  std::size_t budget_, used_ = 0;
  Random noise_;
  double best_observed_ = std::numeric_limits<double>::infinity();
  double true_value_at_best_ = std::numeric_limits<double>::infinity();
};

}  // namespace skillforge::bench
