// Experiment data as JSON, with the field names users and objectives see (units in names).
#pragma once

#include <nlohmann/json.hpp>

#include "experiment/experiment.hpp"

namespace skillforge::kernel {

nlohmann::ordered_json toJson(const ExperimentOutcome& data);
// The inverse, for data `skillforge run --json` wrote. Throws InputError naming `where` and the
// field for what is missing or of the wrong type.
ExperimentOutcome experimentFromJson(const nlohmann::json& json, const std::string& where);

}  // namespace skillforge::kernel
