// "Did you mean ...?" for misspelt keys and plugin names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace skillforge::kernel {

// The candidate closest to `word` by edit distance (case-insensitive), or the one candidate the
// word abbreviates (3 letters or more), or "" when none is close enough to be a plausible typo.
std::string nearestName(std::string_view word, const std::vector<std::string>& candidates);

// "a, b, c" (or "(none)").
std::string joinNames(const std::vector<std::string>& names);

}  // namespace skillforge::kernel
