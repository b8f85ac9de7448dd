// Scoring an experiment (thesis §3.3.3): a fitness, higher is better. Either a Lua script's
// `objective(exp)` or one of the thesis's fitness functions built in (eq. 3.1, 3.3, 3.4).
//   objectiveScript = "objectives/side_kick.lua";
//   objective = "sideKick";  |  "forwardKick"  |  "distanceKick"; objectiveTarget = 5.0;
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/plugin_registry.hpp"
#include "experiment/experiment.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

class Objective {
 public:
  virtual ~Objective() = default;
  // Throws InputError for an objective that cannot score (a Lua error, a non-number result).
  virtual double score(const ExperimentData& experiment) = 0;
};

// Makes one objective per worker (a Lua state is not shared between threads).
using ObjectiveFactory = std::function<std::unique_ptr<Objective>()>;

// The config's objective: `objectiveScript` (a file, relative to the config) or `objective`, a
// group { name = ...; settings } (a string name is made one): a built-in (with `objectiveTarget`
// for distanceKick) or an objective plugin from `registry`. Throws InputError naming file:line.
// The factory is tried once here, so a script with a syntax error fails before any work.
ObjectiveFactory objectiveFromConfig(const Settings& config, PluginRegistry& registry);

// The names of the built-in objectives, for messages and docs.
const char* builtinObjectiveNames();

// Equation 3.2: the normal density with mean mu and variance sigma2.
double bell(double x, double mu = 0.0, double sigma2 = 1.0);

}  // namespace skillforge::kernel
