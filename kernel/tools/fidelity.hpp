// How closely a simulator behaves like the official server: the recorded captures of
// rcssserver3d (../shared/simspark-captures) replayed on it, signal by signal.
//  - stand: the robot beamed with every joint at 0, 300 cycles of zero speeds: foot force, height;
//  - motion: the recorded speed commands (a squat and a leg swing), each sent after the percept
//    it answered, as the agent sent them, so the simulator's own latency shows (the server's: a
//    command answering percept k first shows in percept k + 2): joint angles, gyro, torso height
//    against every recorded cycle;
//  - ball: sent at 3 m/s on flat ground: where and when it stops.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skillforge/simulator.hpp"

namespace skillforge::kernel {

struct SignalError {
  std::string name;
  double rms = 0, max_abs = 0;
  double recorded_range = 0;  // max - min of the recording: how much it moved
};

struct FidelityReport {
  double stand_force_recorded_n = 0, stand_force_simulated_n = 0;
  double stand_height_recorded_m = 0, stand_height_simulated_m = 0;
  std::vector<SignalError> joints;  // the joints that move in the motion capture (deg)
  SignalError gyro_x, gyro_y, gyro_z, torso_height;
  double ball_stop_recorded_m = 0, ball_stop_simulated_m = 0;
  double ball_stop_time_recorded_s = 0, ball_stop_time_simulated_s = 0;
};

// Throws InputError when a capture file is missing or damaged. With `plots_dir`, writes SVG
// overlays of recorded and simulated signals there.
FidelityReport measureFidelity(Simulator& simulator, const std::filesystem::path& captures,
                               const std::filesystem::path& plots_dir = {});

nlohmann::ordered_json toJson(const FidelityReport& report);

}  // namespace skillforge::kernel
