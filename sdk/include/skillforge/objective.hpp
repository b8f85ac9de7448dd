// A fitness function, shipped as a plugin: `objective = "name";` or, with settings,
// `objective = { name = "kick_to_point"; x = 4.0; };` in a behaviour optimization's config.
// It scores one experiment (higher is better); the kernel averages the numExp experiments of a
// candidate. The fields are the experiment protocol's data (thesis §3.3.3), with the names the
// Lua objectives' `exp` table has (`plugins/objectives/lua`).
#pragma once

#include <string>

#include "skillforge/settings.hpp"
#include "skillforge/version.hpp"
#include "skillforge/world.hpp"

namespace skillforge {

struct ExperimentOutcome {
  double behaviour_duration_s = 0;
  bool fell = false;                 // fallen at any time from the start of the behaviour on
  double stabilization_time_s = 0;   // from the beam to the start of the behaviour
  bool stabilized = true;            // with gyro stabilization: reached before the timeout
  Vec3 agent_initial_position_m, agent_final_position_m, agent_displacement_m;
  double agent_initial_orientation_deg = 0, agent_final_orientation_deg = 0;
  double agent_turn_deg = 0;         // the heading change summed cycle by cycle: not wrapped at +-180
  double max_tilt_deg = 0;           // the torso's largest lean from upright from the start of the behaviour on: how
                                     // near a fall came, where `fell` says only whether (GroundTruth::fallen)
  Vec3 ball_initial_position_m, ball_final_position_m, ball_displacement_m;
  double simulation_time_s = 0;      // simulated time of the whole experiment
  std::string failure;               // why the experiment did not run to its end (a simulation error, a
                                     // behaviour that never finished); empty when it did. An objective is
                                     // only asked to score an experiment that ran to its end.
};

struct ObjectiveContext {
  const Settings& settings;  // the plugin's settings, checked against its schema
};

class SKILLFORGE_EXPORT Objective {
 public:
  virtual ~Objective() = default;
  // The experiment's fitness, higher is better; a finite number. Throw InputError for an
  // experiment it cannot score because of the user's settings: the run stops with the message.
  virtual double score(const ExperimentOutcome& experiment) = 0;
};

}  // namespace skillforge
