#include "experiment/experiment_json.hpp"

#include <cmath>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {
nlohmann::ordered_json xyz(const Vec3& v) { return {{"x", v.x}, {"y", v.y}, {"z", v.z}}; }
}  // namespace

nlohmann::ordered_json toJson(const ExperimentOutcome& d) {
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
      {"max_tilt_deg", d.max_tilt_deg},
      {"ball_initial_position_m", xyz(d.ball_initial_position_m)},
      {"ball_final_position_m", xyz(d.ball_final_position_m)},
      {"ball_displacement_m", xyz(d.ball_displacement_m)},
      {"simulation_time_s", d.simulation_time_s},
  };
  return out;
}

ExperimentOutcome experimentFromJson(const nlohmann::json& j, const std::string& where) {
  const auto field = [&](const char* name) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(name)) throw InputError(where + ": no '" + name + "' in the experiment's data");
    return j.at(name);
  };
  const auto number = [&](const char* name) {
    const nlohmann::json& v = field(name);
    if (!v.is_number()) throw InputError(where + ": '" + std::string(name) + "' must be a number");
    return v.get<double>();
  };
  const auto vec = [&](const char* name) {
    const nlohmann::json& v = field(name);
    for (const char* axis : {"x", "y", "z"})
      if (!v.is_object() || !v.contains(axis) || !v.at(axis).is_number())
        throw InputError(where + ": '" + std::string(name) + "' must be {x, y, z}");
    return Vec3{v.at("x").get<double>(), v.at("y").get<double>(), v.at("z").get<double>()};
  };
  ExperimentOutcome d;
  if (const nlohmann::json& f = field("failure"); f.is_string()) d.failure = f.get<std::string>();
  d.behaviour_duration_s = number("behaviour_duration_s");
  d.fell = field("fell").is_boolean() && field("fell").get<bool>();
  d.stabilization_time_s = number("stabilization_time_s");
  d.stabilized = field("stabilized").is_boolean() && field("stabilized").get<bool>();
  d.agent_initial_position_m = vec("agent_initial_position_m");
  d.agent_final_position_m = vec("agent_final_position_m");
  d.agent_displacement_m = vec("agent_displacement_m");
  d.agent_initial_orientation_deg = number("agent_initial_orientation_deg");
  d.agent_final_orientation_deg = number("agent_final_orientation_deg");
  d.agent_turn_deg = number("agent_turn_deg");
  // Recordings made before SDK 0.7 have no tilt: unknown, not upright.
  d.max_tilt_deg = j.is_object() && j.contains("max_tilt_deg") ? number("max_tilt_deg") : std::nan("");
  d.ball_initial_position_m = vec("ball_initial_position_m");
  d.ball_final_position_m = vec("ball_final_position_m");
  d.ball_displacement_m = vec("ball_displacement_m");
  d.simulation_time_s = number("simulation_time_s");
  return d;
}

}  // namespace skillforge::kernel
