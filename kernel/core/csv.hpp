// CSV fields as the run logs write them and read them back: quoted when they hold a comma, a
// quote or a line break (which becomes a space); "" inside quotes is a quote.
#pragma once

#include <string>
#include <vector>

namespace skillforge::kernel {

std::string csvField(const std::string& text);
std::vector<std::string> csvSplit(const std::string& line);

}  // namespace skillforge::kernel
