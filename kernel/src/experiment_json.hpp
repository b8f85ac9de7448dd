// Experiment data as JSON, with the field names users and objectives see (units in names).
#pragma once

#include <nlohmann/json.hpp>

#include "experiment.hpp"

namespace skillforge::kernel {

nlohmann::ordered_json toJson(const ExperimentData& data);

}  // namespace skillforge::kernel
