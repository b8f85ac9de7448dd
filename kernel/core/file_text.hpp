// A whole file as a string (empty when it cannot be read: callers check existence first when
// that matters).
#pragma once

#include <filesystem>
#include <string>

namespace skillforge::kernel {

std::string readFileText(const std::filesystem::path& file);

}  // namespace skillforge::kernel
