// `skillforge compare`: the experiments of one run config on two simulators, side by side, so a
// user sees whether a behaviour tuned on one (the embedded Simbody NAO) holds on the other (the
// official server) before a match. Both sides run the same experiments with the same seeds, so
// noise, where a simulator has it, is drawn the same way; every cycle is recorded and the two
// runs are compared cycle by cycle from the start of each experiment.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimization/run_job.hpp"

namespace skillforge::kernel {

enum class Side { A, B };

struct ComparedSimulator {
  std::string name;   // the simulator plugin's
  std::string file;   // the file its simulator group came from
  Settings settings;  // checked, defaults filled
  // "simspark (configs/simulation/simspark.cfg)"
  std::string label() const { return name + " (" + file + ")"; }
};

// One side of one experiment, every cycle from its reset.
struct ExperimentRecording {
  ExperimentOutcome data;
  std::vector<JointAngles> joint_angle_deg;
  std::vector<GroundTruth> truth;
};

// What the report gives of one side of an experiment.
struct SideNumbers {
  double ball_distance_m = 0;     // the ball's displacement in x, y: its length
  double ball_direction_deg = 0;  // and its direction: 0 forward, 90 to the left; NaN: it did not move
  double fell = 0;                // 1 or 0; in a mean, the fall rate
  double agent_dx_m = 0, agent_dy_m = 0;
  double agent_turn_deg = 0;
  double behaviour_duration_s = 0;
  static SideNumbers of(const ExperimentOutcome& data);
};

// B against A: B - A where that means something, and the runs compared cycle by cycle.
struct Differences {
  double ball_distance_m = 0, ball_direction_deg = 0;  // the direction wrapped to [-180, 180] (NaN: a ball
                                                       // that did not move has none)
  double falls_agree = 1;  // 1 or 0; in a mean, the share of experiments where they agree
  double agent_dx_m = 0, agent_dy_m = 0, agent_turn_deg = 0, behaviour_duration_s = 0;
  // Over the cycles both runs have, aligned by their index from the start of the experiment.
  // NaN when there are none (a side that failed before its first cycle).
  std::size_t cycles_compared = 0;
  double joint_angle_rms_deg;  // every joint's difference, all 22 together
  JointAngles joint_angle_rms_per_joint_deg;
  double torso_height_rms_m;
  Differences();
  std::size_t worstJoint() const;  // the index of the largest per-joint RMS
};

// Compares two recordings of one experiment.
Differences compareRecordings(const ExperimentRecording& a, const ExperimentRecording& b);

// Runs one experiment of `setup`'s behaviour (its starting parameters) and records every cycle.
// `more` gives more observers of it, asked again when the experiment starts over (a server
// replaced mid-experiment): the first attempt's cycles are not the experiment's. `experiment`,
// its number in the run, picks its lead-in.
ExperimentRecording recordExperiment(const ExperimentSetup& setup, Simulator& simulator, std::uint64_t seed,
                                     const std::function<CycleObserver()>& more = {}, std::uint64_t experiment = 0);

struct ExperimentComparison {
  int index = 0;
  std::uint64_t seed = 0;
  ExperimentOutcome a, b;
  std::size_t cycles_a = 0, cycles_b = 0;
  Differences difference;
  bool failed() const { return !a.failure.empty() || !b.failure.empty(); }
};

// The mean of each number over the experiments that ran to their end on both sides (a failed
// one's numbers are of an experiment cut short); directions are circular means.
struct ComparisonMean {
  int experiments = 0;
  SideNumbers a, b;
  Differences difference;
};

struct ComparisonReport {
  std::string config;
  std::uint64_t seed = 0;
  ComparedSimulator a, b;
  std::vector<ExperimentComparison> experiments;
  bool anyFailed() const;
  ComparisonMean mean() const;
};

nlohmann::ordered_json toJson(const ComparisonReport& report);

class SimulatorComparison {
 public:
  // `simulator_files`: one FILE (A: the config's own simulator, B: FILE's) or two (A, B). Throws
  // InputError for a config that is not a run config (a plan config, a benchmark problem), for
  // anything RunJob rejects, and for a FILE without a simulator group. `behaviour` (--behaviour)
  // replaces the config's behaviour file on both sides.
  SimulatorComparison(const std::filesystem::path& config_file, PluginRegistry& registry,
                      std::optional<std::uint64_t> seed, const std::vector<std::string>& simulator_files,
                      const std::optional<std::filesystem::path>& behaviour = std::nullopt);
  ~SimulatorComparison();

  const ComparedSimulator& simulator(Side side) const { return side == Side::A ? a_ : b_; }
  std::string behaviourName() const;
  int experiments() const;
  // Where the simulators leave what a user needs to debug a failure (a server's log).
  void setDiagnosticsDir(const std::filesystem::path& dir);

  struct Hooks {
    // More observers of one side's experiment k (the trace files of --out). Asked again when
    // the experiment starts over (a server replaced mid-experiment): the first attempt's cycles
    // are not the experiment's.
    std::function<CycleObserver(Side, int k)> observe;
    // After experiment k ran on both sides, with both recordings (the plots of --out).
    std::function<void(int k, const ExperimentRecording& a, const ExperimentRecording& b)> compared;
  };
  // Experiment k of both sides, then k + 1, each side on one simulator instance of its own.
  ComparisonReport run(const Hooks& hooks = {}) const;

 private:
  std::string config_;
  ComparedSimulator a_, b_;
  std::unique_ptr<RunJob> job_a_, job_b_;
};

}  // namespace skillforge::kernel
