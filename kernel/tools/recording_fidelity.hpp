// A simulator held against the official server's recordings (server_recording.hpp): each
// recording's run config run again on the simulator, its outcome and every cycle set beside the
// server's, and what it must match:
//   every recording          falls agree
//   kicks and a rolled ball  the ball's distance within 10% of the server's, or 0.15 m
//   walks (20 cycles)        the displacement within 10%, or 0.10 m; the turn within 15 deg
//                            (a walk that falls on the server: its fall, as it rolls on)
//   probes (swings, a squat, standing on one leg, a fall)
//                            every joint within 2 deg RMS, the torso's height within 1 cm RMS
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.hpp"
#include "tools/server_recording.hpp"

namespace skillforge::kernel {

enum class RecordingKind { Probe, Kick, Walk, BallRoll };

struct RecordingFidelity {
  std::string name, set;
  RecordingKind kind = RecordingKind::Probe;
  ExperimentOutcome server, simulated;
  Differences difference;           // the simulated run against the server's, cycle by cycle
  double displacement_error_m = 0;  // |simulated - server| agent displacement in x, y
  std::vector<std::string> misses;  // the bounds above it misses; empty: it holds
};

// Runs every recording on the simulator `simulator` names (a simulator group; none: each
// config's own). Throws InputError for a recording whose config does not load.
std::vector<RecordingFidelity> measureRecordings(const std::vector<ServerRecording>& recordings, PluginRegistry& registry,
                                                 const std::optional<Value>& simulator);

nlohmann::ordered_json toJson(const std::vector<RecordingFidelity>& results);
const char* toString(RecordingKind kind);

}  // namespace skillforge::kernel
