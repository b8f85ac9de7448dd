// `skillforge run`: numExp experiments of a configured behaviour, without optimizing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "experiment/experiment_setup.hpp"

namespace skillforge::kernel {

class RunJob {
 public:
  static SettingsSchema schema();

  // Throws InputError for anything wrong in the config or its plugins.
  // `overrides` (--simulator FILE, --behaviour FILE) replace the config's simulator or behaviour.
  RunJob(const std::filesystem::path& config_file, PluginRegistry& registry, std::optional<std::uint64_t> seed,
         const ExperimentOverrides& overrides = {});

  const ExperimentSetup& setup() const { return *setup_; }
  ExperimentSetup& setup() { return *setup_; }
  std::uint64_t seed() const { return seed_; }

  // The experiments, in order; a failed one has its `failure` set.
  std::vector<ExperimentOutcome> run(const CycleObserver& observer = {}) const;

  // Experiment k's noise seed: what makes every experiment repeatable on its own.
  static std::uint64_t experimentSeed(std::uint64_t run_seed, std::uint64_t k);

 private:
  std::uint64_t seed_ = 0;
  std::unique_ptr<ExperimentSetup> setup_;
};

}  // namespace skillforge::kernel
