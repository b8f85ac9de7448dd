#include "core/file_text.hpp"

#include <fstream>
#include <sstream>

namespace skillforge::kernel {

std::string readFileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace skillforge::kernel
