#include "experiment_json.hpp"

namespace skillforge::kernel {
namespace {
nlohmann::ordered_json xyz(const Vec3& v) { return {{"x", v.x}, {"y", v.y}, {"z", v.z}}; }
}  // namespace

nlohmann::ordered_json toJson(const ExperimentData& d) {
  nlohmann::ordered_json out = {
      {"failure", d.failure.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(d.failure)},
      {"behaviour_duration_s", d.behaviour_duration_s},
      {"fell", d.fell},
      {"stabilization_time_s", d.stabilization_time_s},
      {"stabilized", d.stabilized},
      {"agent_initial_position_m", xyz(d.agent_initial_position_m)},
      {"agent_final_position_m", xyz(d.agent_final_position_m)},
      {"agent_displacement_m", xyz(d.agent_displacement_m)},
      {"agent_initial_orientation_deg", d.agent_initial_orientation_deg},
      {"agent_final_orientation_deg", d.agent_final_orientation_deg},
      {"agent_turn_deg", d.agent_turn_deg},
      {"ball_initial_position_m", xyz(d.ball_initial_position_m)},
      {"ball_final_position_m", xyz(d.ball_final_position_m)},
      {"ball_displacement_m", xyz(d.ball_displacement_m)},
      {"simulation_time_s", d.simulation_time_s},
  };
  return out;
}

}  // namespace skillforge::kernel
