#include "core/settings_json.hpp"

namespace skillforge::kernel {

nlohmann::ordered_json settingsJson(const Value& v) {
  switch (v.type()) {
    case Value::Type::Bool: return v.asBool();
    case Value::Type::Int: return v.asInt();
    case Value::Type::Float: return v.asFloat();
    case Value::Type::String: return v.asString();
    case Value::Type::List: {
      nlohmann::ordered_json out = nlohmann::ordered_json::array();
      for (const auto& item : v.items()) out.push_back(settingsJson(item));
      return out;
    }
    case Value::Type::Group: {
      nlohmann::ordered_json out = nlohmann::ordered_json::object();
      for (const auto& [key, value] : v.members()) out[key] = settingsJson(value);
      return out;
    }
  }
  return nullptr;
}

}  // namespace skillforge::kernel
