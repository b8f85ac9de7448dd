// Text put into SVG and HTML: & < > " escaped, so a name with any of them shows as itself.
#pragma once

#include <string>

namespace skillforge::kernel {

std::string escapeMarkup(const std::string& text);

}  // namespace skillforge::kernel
