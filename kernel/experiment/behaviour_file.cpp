#include "experiment/behaviour_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <tinyxml2.h>

#include "skillforge/error.hpp"

namespace skillforge::kernel {

std::string skillPluginForBehaviour(const std::filesystem::path& file, const std::vector<std::string>& available) {
  const std::string name = file.string();
  if (!std::ifstream(file))
    throw InputError(name + ": cannot read the behaviour file (does it exist?)");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(name.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(name + ":" + std::to_string(doc.ErrorLineNum()) + ": not well-formed XML: " +
                     (doc.ErrorStr() ? doc.ErrorStr() : "?"));
  const tinyxml2::XMLElement* root = doc.RootElement();
  const char* type = root ? root->Attribute("type") : nullptr;
  if (!type || !*type)
    throw InputError(name + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                     ": the root element needs type=\"SlotBehavior\", \"StepBehavior\", \"CPGBehavior\" or \"GaitBehavior\"");
  std::string model = type;
  const std::string suffix = "Behavior";
  if (model.size() > suffix.size() && model.compare(model.size() - suffix.size(), suffix.size(), suffix) == 0)
    model.resize(model.size() - suffix.size());
  std::transform(model.begin(), model.end(), model.begin(), [](unsigned char c) { return std::tolower(c); });
  if (std::find(available.begin(), available.end(), model) == available.end()) {
    std::string names;
    for (const std::string& a : available) names += (names.empty() ? "" : ", ") + a;
    throw InputError(name + ":" + std::to_string(root->GetLineNum()) + ": type=\"" + type + "\" names the skill model '" +
                     model + "', which no skill plugin provides (skill plugins: " + names +
                     "; type=\"SlotBehavior\" is read by 'slot'); fix the type, or load that plugin");
  }
  return model;
}

}  // namespace skillforge::kernel
