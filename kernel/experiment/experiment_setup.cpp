#include "experiment/experiment_setup.hpp"

#include <iostream>
#include <mutex>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "experiment/behaviour_loader.hpp"

namespace skillforge::kernel {

SettingsSchema ExperimentSetup::schema() {
  return {
      {"simulator", Value::group(), pluginGroupHelp(PluginKind::Simulator, "the simulator")},
      requiredSetting("behaviour", Value::group(),
                      "the behaviour: { file = \"....xml\"; model = \"slot\" (default: from its type); "
                      "the skill model's settings }"),
      {"experiment", Value::group(), "how an experiment runs (thesis §3.3.2): beams, waits, numExp"},
  };
}

ExperimentSetup::ExperimentSetup(const Settings& config, PluginRegistry& registry, const ExperimentOverrides& overrides) {
  simulator_ = selectSimulator(registry, config.at("simulator"), overrides.simulator);

  const Value& behaviour_group = config.at("behaviour");
  const Value* file = behaviour_group.find("file");
  if (!file || !file->is(Value::Type::String))
    throw InputError(behaviour_group.where.describe() + ": 'behaviour' needs file = \"....xml\" (the behaviour to run)");
  behaviour_file_ = overrides.behaviour ? *overrides.behaviour : resolveConfigPath(*file);
  if (overrides.behaviour && !std::filesystem::is_regular_file(behaviour_file_))
    throw InputError(behaviour_file_.string() + ": no such behaviour file (given with --behaviour)");
  skill_ = selectSkillModel(registry, behaviour_group, behaviour_file_);
  const std::string behaviour_path = behaviour_file_.string();
  behaviour_ = makeSkillModel(*skill_.plugin, SkillModelContext{skill_.settings, behaviour_path});

  const Settings experiment = applySchema(config.at("experiment"), ExperimentProtocol::schema(), "the experiment");
  protocol_ = ExperimentProtocol::fromSettings(experiment);
  num_exp_ = overrides.experiments ? *overrides.experiments : static_cast<int>(experiment.integer("numExp"));
  if (num_exp_ < 1) throw InputError("--experiments " + std::to_string(num_exp_) + ": give at least 1");
  const Value& prepare = experiment.at("prepare");
  if (!prepare.asString().empty()) prepare_ = loadBehaviour(registry, resolveConfigPath(prepare), prepare);
  for (const Value& item : experiment.at("leadIn").items()) {  // "": none, straight from the wait
    std::vector<LoadedBehaviour> sequence;
    for (const Value& lead_in : item.is(Value::Type::List) ? item.items() : Value::Items{item})
      if (!lead_in.asString().empty()) sequence.push_back(loadBehaviour(registry, resolveConfigPath(lead_in), lead_in));
    lead_ins_.push_back(std::move(sequence));
  }
  checkSimulator(*simulator_.plugin, SimulatorContext{simulator_.settings, 0, {}});  // bad settings fail before any work
}

std::unique_ptr<Simulator> ExperimentSetup::makeSimulator(std::uint64_t seed) const {
  return kernel::makeSimulator(*simulator_.plugin, SimulatorContext{simulator_.settings, seed, diagnostics_dir_.string()});
}

ExperimentOutcome ExperimentSetup::run(Simulator& simulator, const ParameterVector& values, std::uint64_t seed,
                                       const CycleObserver& observer, std::uint64_t experiment) const {
  // A simulator whose server crashed or hung mid-experiment restarts it and says so: run the
  // experiment again from the start, same seed, fresh behaviours, so nothing of it is lost.
  constexpr int kAttempts = 3;
  for (int attempt = 1;; ++attempt) {
    const std::unique_ptr<Skill> skill = behaviour_->build(values);
    std::unique_ptr<Skill> prepare;
    if (prepare_.model) prepare = prepare_.build();
    std::vector<std::unique_ptr<Skill>> lead_in;
    ExperimentLeadUp lead_up{prepare.get(), {}};
    if (!lead_ins_.empty())
      for (const LoadedBehaviour& b : lead_ins_[experiment % lead_ins_.size()]) {
        lead_in.push_back(b.build());
        lead_up.lead_in.push_back(lead_in.back().get());
      }
    try {
      return runExperiment(simulator, *skill, lead_up, protocol_, seed, observer);
    } catch (const SimulatorRestarted& e) {
      {  // whole lines, whichever worker says it
        static std::mutex stderr_lines;
        const std::lock_guard<std::mutex> lock(stderr_lines);
        std::cerr << "skillforge: note: " << e.what()
                  << (attempt < kAttempts ? "; the experiment runs again\n" : "; giving up on this experiment\n");
      }
      if (attempt == kAttempts) {
        ExperimentOutcome failed;
        failed.failure = std::string(e.what()) + " (gave up after " + std::to_string(kAttempts) + " attempts)";
        return failed;
      }
    }
  }
}

}  // namespace skillforge::kernel
