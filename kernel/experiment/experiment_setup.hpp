// The part of a config that says what one experiment is: the simulator, the behaviour (and the
// skill plugin that reads it) and the protocol. `skillforge run` executes it; an optimization
// evaluates a candidate with it.
//   simulator  = { name = "simbody"; mode = "fast"; };
//   behaviour  = { file = "../behaviors/side_kick_left.xml"; slots = ["kick"]; };
//   experiment = { numExp = 1; beamAgent = [0.0, 0.0, 0.0]; beamBall = [0.1, 0.1]; ... };
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"
#include "experiment/behaviour_loader.hpp"
#include "experiment/experiment.hpp"
#include "skillforge/simulator.hpp"
#include "skillforge/skill.hpp"

namespace skillforge::kernel {

// What the command line replaces in a config's experiment, so a shipped config serves without a copy.
struct ExperimentOverrides {
  std::optional<Value> simulator;                  // --simulator FILE: its simulator group
  std::optional<std::filesystem::path> behaviour;  // --behaviour FILE: the behaviour (a run's best.xml, say)
  std::optional<int> experiments;                  // --experiments N: numExp
};

class ExperimentSetup {
 public:
  // The top-level settings it reads; a job's schema includes them.
  static SettingsSchema schema();

  // From a checked config, with `overrides` replacing its simulator group or its behaviour file.
  // Throws InputError for anything wrong in these groups. No simulator is built.
  ExperimentSetup(const Settings& config, PluginRegistry& registry, const ExperimentOverrides& overrides = {});

  const SkillModel& behaviour() const { return *behaviour_; }
  const std::filesystem::path& behaviourFile() const { return behaviour_file_; }
  const SelectedPlugin& simulatorPlugin() const { return simulator_; }
  const SelectedPlugin& skillPlugin() const { return skill_; }
  const ExperimentProtocol& protocol() const { return protocol_; }
  int experimentsPerEvaluation() const { return num_exp_; }

  // A new, independent simulator instance (one per worker).
  std::unique_ptr<Simulator> makeSimulator(std::uint64_t seed) const;
  // Where simulators leave what a user needs to debug a failure (the run directory).
  void setDiagnosticsDir(std::filesystem::path dir) { diagnostics_dir_ = std::move(dir); }

  // Runs one experiment of the behaviour with these parameter values on `simulator`;
  // `experiment` (its number in a run or an evaluation) picks its lead-in.
  ExperimentOutcome run(Simulator& simulator, const ParameterVector& values, std::uint64_t seed,
                        const CycleObserver& observer = {}, std::uint64_t experiment = 0) const;

 private:
  SelectedPlugin simulator_, skill_;
  std::filesystem::path behaviour_file_, diagnostics_dir_;
  std::unique_ptr<SkillModel> behaviour_;
  LoadedBehaviour prepare_;             // none: no model
  std::vector<std::vector<LoadedBehaviour>> lead_ins_;  // experiment k takes over from lead_ins_[k mod n], in order
  ExperimentProtocol protocol_;
  int num_exp_ = 1;
};

}  // namespace skillforge::kernel
