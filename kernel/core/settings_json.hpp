// Checked settings as JSON, as run summaries and reports give a plugin's settings.
#pragma once

#include <nlohmann/json.hpp>

#include "skillforge/settings.hpp"

namespace skillforge::kernel {

nlohmann::ordered_json settingsJson(const Value& v);

}  // namespace skillforge::kernel
