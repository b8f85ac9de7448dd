#include "behaviour_xml.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <skillforge/error.hpp>
#include <skillforge/joints.hpp>

namespace skillforge::skills {
namespace {

std::string numberText(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::string xmlNumber(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

BehaviourXml::BehaviourXml(const std::string& file, const std::string& type)
    : file_(file), doc_(std::make_unique<tinyxml2::XMLDocument>()) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot read the behaviour file (does it exist?)");
  std::stringstream text;
  text << in.rdbuf();
  // FCPortugal's files name joints by DTD entities (id="&lleg2;"); tinyxml2 reads no DTD, so
  // the entities of joint names become the names themselves (same length of lines kept).
  static const std::regex entity("&((head|larm|rarm|lleg|rleg)[0-9]);");
  const std::string source = std::regex_replace(text.str(), entity, "$1");

  if (doc_->Parse(source.c_str(), source.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(file + ":" + std::to_string(doc_->ErrorLineNum()) + ": malformed XML: " +
                     doc_->ErrorName() + (doc_->ErrorStr() ? std::string(" (") + doc_->ErrorStr() + ")" : ""));
  const tinyxml2::XMLElement* behaviour = doc_->RootElement();
  if (!behaviour || std::string(behaviour->Name()) != "behavior")
    throw InputError(file + ":" + std::to_string(behaviour ? behaviour->GetLineNum() : 1) +
                     ": the root element must be <behavior name=\"...\" type=\"" + type + "\">");
  const char* found_type = behaviour->Attribute("type");
  if (!found_type)
    throw InputError(where(*behaviour) + ": <behavior> needs type=\"" + type + "\"");
  if (type != found_type)
    throw InputError(where(*behaviour) + ": behaviour type '" + found_type + "', but this model reads '" +
                     type + "' (known types: StepBehavior, SlotBehavior, CPGBehavior, GaitBehavior)");
  if (!behaviour->Attribute("name") || !*behaviour->Attribute("name"))
    throw InputError(where(*behaviour) + ": <behavior> needs a name=\"...\"");
}

std::string BehaviourXml::where(const tinyxml2::XMLElement& element) const {
  return file_ + ":" + std::to_string(element.GetLineNum());
}

double BehaviourXml::number(const tinyxml2::XMLElement& element, const char* attribute, double fallback,
                            bool required) const {
  const char* text = element.Attribute(attribute);
  if (!text) {
    if (required)
      throw InputError(where(element) + ": <" + element.Name() + "> needs " + attribute + "=\"...\"");
    return fallback;
  }
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    throw InputError(where(element) + ": " + attribute + "=\"" + text + "\" of <" + element.Name() +
                     "> must be a number");
  return v;
}

double BehaviourXml::duration(const tinyxml2::XMLElement& element, const char* attribute, double fallback,
                              bool required) const {
  const double v = number(element, attribute, fallback, required);
  if (!(v > 0))
    throw InputError(where(element) + ": " + attribute + "=\"" + numberText(v) + "\" of <" + element.Name() +
                     "> must be a positive number of seconds");
  // An hour is longer than any match: more is a typo (1e308), which an optimizer would search.
  if (v > 3600)
    throw InputError(where(element) + ": " + attribute + "=\"" + numberText(v) + "\" of <" + element.Name() +
                     "> is more than an hour (3600 s)");
  return v;
}

std::size_t BehaviourXml::joint(const tinyxml2::XMLElement& element, const char* attribute) const {
  const char* id = element.Attribute(attribute);
  if (!id) throw InputError(where(element) + ": <" + element.Name() + "> needs " + attribute + "=\"<joint>\"");
  if (const auto index = jointIndex(id)) return *index;
  throw InputError(where(element) + ": unknown joint '" + id + "'; valid joints: " + validJointNames());
}

double BehaviourXml::angle(const tinyxml2::XMLElement& element, std::size_t joint_index, const char* attribute,
                           bool required, double fallback) const {
  const double v = number(element, attribute, fallback, required);
  const JointInfo& j = kJoints[joint_index];
  if (v < j.min_deg || v > j.max_deg)
    throw InputError(where(element) + ": " + attribute + "=\"" + numberText(v) + "\" for " + std::string(j.name) +
                     " (" + std::string(j.alias) + ", " + std::string(j.what) + ") is outside its limits [" +
                     numberText(j.min_deg) + ", " + numberText(j.max_deg) + "] degrees");
  return v;
}

void BehaviourXml::onlyChildren(const tinyxml2::XMLElement& parent, const char* allowed) const {
  for (const auto* child = parent.FirstChildElement(); child; child = child->NextSiblingElement())
    if (std::string(child->Name()) != allowed)
      throw InputError(where(*child) + ": unexpected <" + child->Name() + "> in <" + parent.Name() +
                       ">; expected <" + allowed + ">");
}

void BehaviourXml::onlyAttributes(const tinyxml2::XMLElement& element, const std::vector<const char*>& allowed) const {
  for (const auto* a = element.FirstAttribute(); a; a = a->Next()) {
    bool known = false;
    std::string list;
    for (const char* name : allowed) {
      known = known || std::string(a->Name()) == name;
      list += std::string(list.empty() ? "" : ", ") + name;
    }
    if (!known)
      throw InputError(where(element) + ": <" + element.Name() + "> has no attribute '" + a->Name() + "' (it has: " + list + ")");
  }
}

}  // namespace skillforge::skills
