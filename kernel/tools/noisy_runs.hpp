// Noisy runs of the official server, as test data (tests/data/server-noisy-runs). A walk of 20
// cycles is chaotic: a micrometre in its first pose ends it degrees elsewhere, so one run of it,
// on the server or on a model, is one draw, and two models agree on it only by luck. What a model
// can predict is the spread of its endings when every run starts a little off, as an agent's
// beam does, and for a kick how far the ball goes from a robot that never stands quite where it
// meant to. One folder per shipped walk and kick:
//   run.cfg        the run config (an @include of a shipped one)
//   outcomes.json  its experiments on rcssserver3d with the beam noise below (`skillforge run
//                  --experiments N --json`)
// and, beside the folders, server_simulator.cfg: the simulator file they were recorded with; its
// beamNoise and beamAngleNoise are added to the simulator measured, so both start off alike
// (the same seed draws the same beams).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.hpp"
#include "experiment/experiment.hpp"

namespace skillforge::kernel {

struct NoisyRuns {
  std::string name;                      // the folder's: "walk_Back", "side_kick_left"
  std::filesystem::path config;          // run.cfg
  std::vector<ExperimentOutcome> server; // outcomes.json
};

struct NoisyRunsSet {
  double beam_noise_m = 0, beam_angle_noise_deg = 0;  // server_simulator.cfg's
  std::vector<NoisyRuns> walks;                        // walks and kicks, in order of name
};

// Throws InputError naming the file for a folder that lacks a file or whose files do not read.
NoisyRunsSet readNoisyRuns(const std::filesystem::path& dir);

// How the endings of a walk's or a kick's runs spread: the falls, the ball's distance (every run:
// a kick that falls after it has kicked), and over the runs that stood, the mean and standard
// deviation of the agent's displacement and turn.
struct Spread {
  int runs = 0, falls = 0;
  double mean_ball_distance_m = 0, sd_ball_distance_m = 0;
  Vec3 mean_displacement_m{};
  double sd_displacement_m = 0;  // of the displacement vector: sqrt(sd x^2 + sd y^2)
  double mean_turn_deg = 0, sd_turn_deg = 0;
};
Spread spreadOf(const std::vector<ExperimentOutcome>& runs);

// What a model's spread must match of the server's, each bound the bound for one run
// (docs/fidelity.md) or the difference that this many runs can resolve, whichever is larger:
//   falls         the shares within two standard errors of their difference (and one run)
//   ball          where either moved it 0.10 m or more: the means within 10% or 0.15 m; the
//                 spreads within a factor of 2 or 0.15 m
//   displacement  the means within 10% or 0.10 m; the spreads within a factor of 2 or 0.03 m
//   turn          the means within 15 deg; the spreads within a factor of 2 or 3 deg
// Displacement and turn are compared over the runs that stood, when both have 3 or more.
std::vector<std::string> spreadMisses(const Spread& server, const Spread& simulated);

struct NoisyRunsFidelity {
  std::string name;
  std::vector<ExperimentOutcome> server_runs, simulated_runs;
  Spread server, simulated;
  std::vector<std::string> misses;  // empty: it holds
};

// Runs every walk's and kick's config as many times as the server did, on the simulator `simulator` names
// (none: the default simulator) with the set's beam noise. A run that fails is a miss of its walk.
std::vector<NoisyRunsFidelity> measureNoisyRuns(const NoisyRunsSet& set, PluginRegistry& registry,
                                                const std::optional<Value>& simulator);

nlohmann::ordered_json toJson(const std::vector<NoisyRunsFidelity>& results);

// Where each run ended, the server's and the simulated side by side, from above (the agent's
// displacement; a fall marked apart), as an SVG picture. Throws InputError when it cannot write.
void writeEndingsPlot(const NoisyRunsFidelity& walk, const std::string& simulated_label, const std::filesystem::path& file);

}  // namespace skillforge::kernel
