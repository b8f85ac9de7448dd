// Analytic test functions for optimizer authors: sphere, rosenbrock, rastrigin and ackley,
// optionally shifted, rotated and noisy. They let an algorithm be tried without a simulator.
// Each is minimized with f = 0 at its optimum; the optimizer maximizes fitness = -f.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "skillforge/parameters.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

class BenchmarkProblem {
 public:
  // The config's `problem` group.
  static SettingsSchema schema();
  static std::vector<std::string> functionNames();

  // From settings checked against schema(). Throws InputError for an unknown function.
  explicit BenchmarkProblem(const Settings& settings);

  const SearchSpace& space() const { return space_; }
  const std::string& function() const { return function_; }
  double noiseSigma() const { return noise_sigma_; }

  // The noise-free value at x.
  double value(const ParameterVector& x) const;
  // What one evaluation observes: the value plus Gaussian noise seeded by (noise_seed, id).
  double observe(const ParameterVector& x, std::uint64_t noise_seed, std::uint64_t evaluation_id) const;

  const Eigen::VectorXd& optimum() const { return optimum_; }

 private:
  std::string function_;
  SearchSpace space_;
  Eigen::VectorXd optimum_;   // where f = 0, in the problem's coordinates
  Eigen::MatrixXd rotation_;  // orthogonal; identity when not rotated
  double noise_sigma_ = 0;
};

}  // namespace skillforge::kernel
