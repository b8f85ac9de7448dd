#include "tools/recording_fidelity.hpp"

#include <cmath>
#include <memory>

#include "experiment/experiment_json.hpp"
#include "optimization/run_job.hpp"
#include "tools/every_core.hpp"
#include "tools/miss_wording.hpp"

namespace skillforge::kernel {
namespace {

RecordingKind kindOf(const std::string& name) {
  if (name.rfind("walk_", 0) == 0) return RecordingKind::Walk;
  if (name.rfind("ball_roll", 0) == 0) return RecordingKind::BallRoll;
  if (name.find("kick") != std::string::npos || name.find("strike") != std::string::npos) return RecordingKind::Kick;
  return RecordingKind::Probe;
}

std::vector<std::string> missesOf(const RecordingFidelity& r) {
  std::vector<std::string> misses;
  if (r.server.fell != r.simulated.fell)
    misses.push_back(std::string("falls disagree (the server's robot ") + (r.server.fell ? "fell" : "stood") + ")");
  if (r.kind == RecordingKind::Kick || r.kind == RecordingKind::BallRoll) {
    const double server = ballDistance(r.server), error = std::abs(ballDistance(r.simulated) - server);
    if (error > std::max(0.10 * server, 0.15))
      misses.push_back("ball distance " + fixedNumber(ballDistance(r.simulated), 3) + " m against " + fixedNumber(server, 3) + " m");
  }
  if (r.kind == RecordingKind::Walk && !r.server.fell) {  // a fallen robot's turn is its roll on the ground
    const double server = std::hypot(r.server.agent_displacement_m.x, r.server.agent_displacement_m.y);
    if (r.displacement_error_m > std::max(0.10 * server, 0.10))
      misses.push_back("displacement off by " + fixedNumber(r.displacement_error_m, 3) + " m (of " + fixedNumber(server, 3) + " m)");
    if (std::abs(r.difference.agent_turn_deg) > 15)
      misses.push_back("turn off by " + fixedNumber(r.difference.agent_turn_deg, 1) + " deg");
  }
  if (r.kind == RecordingKind::Probe) {
    const std::size_t worst = r.difference.worstJoint();
    if (!(r.difference.joint_angle_rms_per_joint_deg[worst] <= 2.0))
      misses.push_back(std::string(kJoints[worst].name) + " " + fixedNumber(r.difference.joint_angle_rms_per_joint_deg[worst], 2) +
                       " deg RMS");
    if (!(r.difference.torso_height_rms_m <= 0.01))
      misses.push_back("torso height " + fixedNumber(r.difference.torso_height_rms_m, 4) + " m RMS");
  }
  return misses;
}

}  // namespace

const char* toString(RecordingKind kind) {
  switch (kind) {
    case RecordingKind::Probe: return "probe";
    case RecordingKind::Kick: return "kick";
    case RecordingKind::Walk: return "walk";
    case RecordingKind::BallRoll: return "ball";
  }
  return "?";
}

std::vector<RecordingFidelity> measureRecordings(const std::vector<ServerRecording>& recordings, PluginRegistry& registry,
                                                 const std::optional<Value>& simulator) {
  // Every config read first (a broken one stops it before anything runs), then every recording
  // on every core, a simulator each.
  std::vector<std::unique_ptr<RunJob>> jobs;
  for (const ServerRecording& recording : recordings)
    jobs.push_back(std::make_unique<RunJob>(recording.config, registry, std::nullopt, ExperimentOverrides{simulator, {}, {}}));
  std::vector<ExperimentRecording> recorded(jobs.size());
  onEveryCore(jobs.size(), [&](std::size_t i) {
    const auto sim = jobs[i]->setup().makeSimulator(jobs[i]->seed());
    recorded[i] = recordExperiment(jobs[i]->setup(), *sim, RunJob::experimentSeed(jobs[i]->seed(), 0));
  });
  std::vector<RecordingFidelity> out;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const ServerRecording& recording = recordings[i];
    const ExperimentRecording& simulated = recorded[i];
    RecordingFidelity r;
    r.name = recording.name;
    r.set = recording.set;
    r.kind = kindOf(recording.name);
    r.server = recording.server.data;
    r.simulated = simulated.data;
    r.difference = compareRecordings(recording.server, simulated);
    r.displacement_error_m = std::hypot(r.difference.agent_dx_m, r.difference.agent_dy_m);
    r.misses = missesOf(r);
    out.push_back(std::move(r));
  }
  return out;
}

nlohmann::ordered_json toJson(const std::vector<RecordingFidelity>& results) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const RecordingFidelity& r : results) {
    const std::size_t worst = r.difference.worstJoint();
    all.push_back({{"name", r.name},
                   {"set", r.set},
                   {"kind", toString(r.kind)},
                   {"holds", r.misses.empty()},
                   {"misses", r.misses},
                   {"server", toJson(r.server)},
                   {"simulated", toJson(r.simulated)},
                   {"cycles_compared", r.difference.cycles_compared},
                   {"joint_angle_rms_deg", r.difference.joint_angle_rms_deg},
                   {"worst_joint", kJoints[worst].name},
                   {"worst_joint_rms_deg", r.difference.joint_angle_rms_per_joint_deg[worst]},
                   {"torso_height_rms_m", r.difference.torso_height_rms_m},
                   {"displacement_error_m", r.displacement_error_m},
                   {"turn_error_deg", r.difference.agent_turn_deg}});
  }
  return all;
}

}  // namespace skillforge::kernel
