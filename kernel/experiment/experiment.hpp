// One experiment, as in the thesis (§3.3.2-3.3.3): beam the agent and the ball, let the agent
// settle, execute the behaviour, wait for the world to come to rest, and collect the data an
// objective scores. It is the kernel's, not a simulator's: every backend runs the same protocol.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment/joint_controller.hpp"
#include "skillforge/objective.hpp"
#include "skillforge/settings.hpp"
#include "skillforge/simulator.hpp"
#include "skillforge/skill.hpp"

namespace skillforge::kernel {

struct ExperimentProtocol {
  double agent_x_m = 0, agent_y_m = 0, agent_heading_deg = 0;  // beamAgent
  std::optional<Vec3> ball_m;                                   // beamBall (on the ground)
  Vec3 ball_velocity_m_s;                                       // ballVelocity, as the behaviour starts
  double wait_before_s = 1.0;
  bool gyro_stabilization = false;  // instead of wait_before: until every gyro axis is in ]-5, 5[
  double gyro_threshold_deg_s = 5.0;
  double stabilization_timeout_s = 3.0;
  double wait_after_s = 3.0;
  bool end_when_still = true;       // end the wait after early once ball and agent are still
  int repeat = 1;                   // the behaviour runs this many times in a row (walk cycles)
  bool end_on_fall = false;         // stop the experiment at the first fall
  double max_behaviour_s = 20.0;    // a behaviour that does not finish by then fails
  JointControllerDefaults controller;

  // The `experiment` group of a config, checked (beams inside the field, times >= 0).
  static SettingsSchema schema();
  static ExperimentProtocol fromSettings(const Settings& checked);
};

// Called after every simulated cycle, with the simulator (for what else it can tell, such as its
// bodies' poses), what the agent perceived, the ground truth and the command of the cycle.
using CycleObserver =
    std::function<void(const Simulator&, const Perception&, const GroundTruth&, const JointVelocities&)>;

// One observer that calls each of `observers` that is set, in order.
inline CycleObserver allOf(std::vector<CycleObserver> observers) {
  observers.erase(std::remove_if(observers.begin(), observers.end(), [](const CycleObserver& o) { return !o; }),
                  observers.end());
  if (observers.empty()) return {};
  return [observers](const Simulator& s, const Perception& p, const GroundTruth& g, const JointVelocities& c) {
    for (const auto& observer : observers) observer(s, p, g, c);
  };
}

// The behaviours an experiment runs besides the one it measures (prepare may be null, lead_in empty).
struct ExperimentLeadUp {
  Skill* prepare = nullptr;  // right after the beam, before the wait: into the starting pose
  std::vector<Skill*> lead_in;  // after the wait, just before the behaviour, in order, with no
                                // pause: what the behaviour takes over from (walks, as a plan chains them)
};

// Runs one experiment and returns what it measured (the SDK's ExperimentOutcome, the one type
// objectives score, --json prints and log.csv holds). Positions are the torso's centre and the
// ball's centre, in field coordinates (m); displacements are final - initial. `seed` seeds the
// simulator's noise. What is measured starts with the behaviour; a fall during the lead-in
// counts as a fall. A simulation error ends the experiment with `failure` set; it does not throw.
ExperimentOutcome runExperiment(Simulator& simulator, Skill& behaviour, const ExperimentLeadUp& lead_up,
                                const ExperimentProtocol& protocol, std::uint64_t seed,
                                const CycleObserver& observer = {});

}  // namespace skillforge::kernel
