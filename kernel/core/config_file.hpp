// Reading a libconfig file into the SDK's Settings tree, and checking settings against a schema.
#pragma once

#include <filesystem>
#include <string>

#include "skillforge/settings.hpp"

namespace skillforge::kernel {

// The whole file as a group. Every value carries its file:line and dotted path.
// Throws InputError: "file: cannot read ..." or "file:line: <libconfig's message>".
Settings readConfigFile(const std::filesystem::path& file);

// `given` checked against `schema`, with every default filled in. `owner` names whose settings
// these are in messages ("optimizer 'ga'"). Throws InputError naming file:line for an unknown
// key (with the nearest known key), a wrong type, a number out of range or a missing key.
Settings applySchema(const Settings& given, const SettingsSchema& schema, const std::string& owner);

// A path written in a config, resolved against the config file's folder when relative.
std::filesystem::path resolveConfigPath(const Value& value);

}  // namespace skillforge::kernel
