// `skillforge calibrate`: measures what each action of a planning domain really does on a
// simulator — the thesis's future work (§5.2) of classifying actions automatically. Each action's
// behaviour is chained, as a plan chains it; after a few warm-up runs every run is measured in
// the frame the agent had when it began: time, forward and sideways displacement, turn.
// The domain file may say how, in a group the planner ignores:
//   Calibration = { simulator = { name = "simbody"; mode = "fast"; }; prepare = "../behaviors/stand.xml";
//                   repetitions = 5; warmup = 2; runs = 10; seed = 1; };
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/plugin_registry.hpp"
#include "planning/planning_domain.hpp"

namespace skillforge::kernel {

struct Measured {
  double mean = 0, std = 0;
};

struct ActionCalibration {
  std::string action;
  int runs = 0, falls = 0;  // measured runs; experiments in which the agent fell
  Measured time_s, dx_m, dy_m, dtheta_deg;
};

// Runs every action of the domain (each must have a behaviour). Throws InputError for a bad
// Calibration group or a behaviour that does not load.
// `simulator` (from --simulator FILE) replaces the Calibration's simulator group; the simulator
// leaves what a user needs to debug a failure in `diagnostics_dir`.
std::vector<ActionCalibration> calibrateDomain(const PlanningDomain& domain, PluginRegistry& registry,
                                               const std::optional<Value>& simulator = std::nullopt,
                                               const std::string& diagnostics_dir = {});

// The domain file again with the measured Time, DeltaX, DeltaY and DeltaT (std in a comment),
// and its behaviours and calibration settings, relative to where it will be written.
std::string calibratedDomainText(const PlanningDomain& domain, const std::vector<ActionCalibration>& measured,
                                 const std::filesystem::path& out_file);

}  // namespace skillforge::kernel
