// Which skill plugin reads a behaviour file: its root element's type attribute names the model,
// <behavior type="SlotBehavior"> -> plugin "slot" (thesis §3.3.4: StepBehavior, SlotBehavior,
// CPGBehavior), and a third party's "KickBehavior" -> plugin "kick".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace skillforge::kernel {

// Throws InputError naming the file (and line) when it cannot be read, is not XML or has no type,
// or when `available` (the skill plugins there are) does not hold the one its type names.
std::string skillPluginForBehaviour(const std::filesystem::path& file, const std::vector<std::string>& available);

}  // namespace skillforge::kernel
