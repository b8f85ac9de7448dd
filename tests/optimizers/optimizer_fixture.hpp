// Running an optimizer plugin on an analytic function, with no simulator: ask, evaluate, tell.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <gtest/gtest.h>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"
#include "run_command.hpp"

namespace skillforge::test {

inline SearchSpace box(std::size_t n, double start, double lo = -10, double hi = 10,
                       ParameterKind kind = ParameterKind::Real) {
  SearchSpace space;
  for (std::size_t i = 0; i < n; ++i) space.push_back({"x" + std::to_string(i), start, lo, hi, kind});
  return space;
}

// Settings for an optimizer: `text` is a libconfig group body ("popSize = 10;").
struct OptimizerRun {
  kernel::PluginRegistry registry{{std::filesystem::path(kPluginDir)}};
  Settings settings;
  std::unique_ptr<Optimizer> optimizer;
  SearchSpace space;
  std::vector<std::pair<ParameterVector, double>> evaluated;

  OptimizerRun(const std::string& name, SearchSpace s, const std::string& text, std::uint64_t seed = 1)
      : space(std::move(s)) {
    const std::string file = writeConfig(testDir(), "optimizer.cfg", "algorithm = { name = \"" + name + "\"; " + text + " };\n");
    const Settings config = kernel::readConfigFile(file);
    const kernel::SelectedPlugin selected = kernel::selectPlugin(registry, PluginKind::Optimizer, config.at("algorithm"));
    settings = selected.settings;
    optimizer = kernel::makeOptimizer(*selected.plugin, OptimizerContext{settings, space, seed});
  }

  // Runs until `evaluations` are spent (or the optimizer is done); returns the best fitness.
  double run(const std::function<double(const ParameterVector&)>& fitness, std::size_t evaluations) {
    double best = -std::numeric_limits<double>::infinity();
    while (evaluated.size() < evaluations && !optimizer->done()) {
      const auto batch = optimizer->ask();
      std::vector<double> f;
      for (const auto& x : batch) {
        f.push_back(fitness(x));
        evaluated.emplace_back(x, f.back());
        best = std::max(best, f.back());
      }
      optimizer->tell(batch, f);
    }
    return best;
  }
};

inline double sphere(const ParameterVector& x) {
  double f = 0;
  for (std::size_t i = 0; i < x.size(); ++i) f += (x[i] - 1.0) * (x[i] - 1.0);
  return -f;
}

}  // namespace skillforge::test
