#include "optimization/run_job.hpp"

#include "core/config_file.hpp"
#include "optimization/optimize_job.hpp"
#include "optimization/thesis_config.hpp"
#include "skillforge/random.hpp"

namespace skillforge::kernel {

SettingsSchema RunJob::schema() {
  SettingsSchema schema = {
      {"name", Value("run"), "names the run"},
      {"seed", Value(1), "the run's seed: the same seed repeats the run exactly", 0},
      listSetting("plugins", Value::Type::String, {},
                  "plugin files to load besides the search path (relative to this config)"),
  };
  for (SettingSpec& spec : ExperimentSetup::schema()) schema.push_back(std::move(spec));
  return schema;
}

std::uint64_t RunJob::experimentSeed(std::uint64_t run_seed, std::uint64_t k) {
  return splitMix64(run_seed * kSplitMix64Increment + k + 1);
}

RunJob::RunJob(const std::filesystem::path& config_file, PluginRegistry& registry,
               std::optional<std::uint64_t> seed, const ExperimentOverrides& overrides) {
  // Settings only an optimization uses may be in the same file: a run ignores them. An optimize
  // config written with the thesis's keys runs too (its behaviour, as its optimization starts).
  const Settings given = readJobConfig(config_file, registry, OptimizeJob::schema());
  Settings mine = Value::group();
  mine.where = given.where;
  mine.path = given.path;
  const SettingsSchema own = schema();
  for (const auto& [key, value] : given.members())
    for (const SettingSpec& spec : own)
      if (spec.key == key) mine.members().emplace_back(key, value);
  const Settings config = applySchema(mine, own, "a run config");
  seed_ = seed ? *seed : static_cast<std::uint64_t>(config.integer("seed"));
  setup_ = std::make_unique<ExperimentSetup>(config, registry, overrides);
}

std::vector<ExperimentOutcome> RunJob::run(const CycleObserver& observer) const {
  const std::unique_ptr<Simulator> simulator = setup_->makeSimulator(seed_);
  const ParameterVector values = initialPoint(setup_->behaviour().parameters());
  std::vector<ExperimentOutcome> out;
  for (int k = 0; k < setup_->experimentsPerEvaluation(); ++k)
    out.push_back(setup_->run(*simulator, values, experimentSeed(seed_, static_cast<std::uint64_t>(k)), observer,
                              static_cast<std::uint64_t>(k)));
  return out;
}

}  // namespace skillforge::kernel
