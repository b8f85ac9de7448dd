// Reading behaviour XML files (tinyxml2) with errors that name file:line: the <behavior> root,
// numeric attributes, joint ids in either naming scheme, angles within the joint limits.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <tinyxml2.h>

namespace skillforge::skills {

class BehaviourXml {
 public:
  // Parses `file` and checks that its root is <behavior name="..." type="`type`">.
  // Throws InputError: unreadable file, malformed XML (file:line), another behaviour type.
  BehaviourXml(const std::string& file, const std::string& type);

  const tinyxml2::XMLElement& root() const { return *doc_->RootElement(); }
  const std::string& file() const { return file_; }
  std::string name() const { return root().Attribute("name"); }

  // "file:line" of an element.
  std::string where(const tinyxml2::XMLElement& element) const;

  // A number attribute; `fallback` when absent, unless `required`. Throws InputError
  // naming file:line when it is not a number or is absent and required.
  double number(const tinyxml2::XMLElement& element, const char* attribute, double fallback,
                bool required = false) const;
  // A positive duration in seconds.
  double duration(const tinyxml2::XMLElement& element, const char* attribute, double fallback,
                  bool required = false) const;
  // The joint index of the element's `id` attribute (hj1 or head1, ...). Throws InputError
  // listing the valid names.
  std::size_t joint(const tinyxml2::XMLElement& element, const char* attribute = "id") const;
  // An angle attribute (degrees) within `joint`'s limits; outside them is an error (the author
  // has the joint's convention wrong, or a typo), never a silent clamp.
  double angle(const tinyxml2::XMLElement& element, std::size_t joint, const char* attribute = "angle",
               bool required = true, double fallback = 0) const;

  // Throws InputError for an element under `parent` not named `allowed`.
  void onlyChildren(const tinyxml2::XMLElement& parent, const char* allowed) const;
  // Throws InputError (file:line) for an attribute not in `allowed`: a typo (kpp="3") would
  // otherwise be ignored without a word.
  void onlyAttributes(const tinyxml2::XMLElement& element, const std::vector<const char*>& allowed) const;

 private:
  std::string file_;
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
};

// Formats a number for XML the way it reads back exactly.
std::string xmlNumber(double v);

}  // namespace skillforge::skills
