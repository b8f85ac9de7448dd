// A plugin's settings: a typed tree of values read from the config, each remembering where in
// which file it was written, and the schema a plugin declares for them.
//
// The kernel checks a plugin's settings against its schema before the plugin is created
// (unknown keys, wrong types, out-of-range numbers all fail with file:line), and fills in the
// defaults, so a plugin reads its settings without checks of its own.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "skillforge/error.hpp"

namespace skillforge {

struct SourceLocation {
  std::string file;  // empty where the value did not come from a file (a default)
  int line = 0;      // 0 where unknown

  std::string describe() const {
    if (file.empty()) return "(default)";
    return line > 0 ? file + ":" + std::to_string(line) : file;
  }
};

class Value {
 public:
  enum class Type { Bool, Int, Float, String, List, Group };
  using Members = std::vector<std::pair<std::string, Value>>;
  using Items = std::vector<Value>;

  Value() : data_(Members{}) {}
  Value(bool v) : data_(v) {}                           // NOLINT(google-explicit-constructor)
  Value(int v) : data_(std::int64_t{v}) {}              // NOLINT(google-explicit-constructor)
  Value(std::int64_t v) : data_(v) {}                   // NOLINT(google-explicit-constructor)
  Value(double v) : data_(v) {}                         // NOLINT(google-explicit-constructor)
  Value(const char* v) : data_(std::string(v)) {}       // NOLINT(google-explicit-constructor)
  Value(std::string v) : data_(std::move(v)) {}         // NOLINT(google-explicit-constructor)
  Value(Items v) : data_(std::move(v)) {}               // NOLINT(google-explicit-constructor)
  static Value group() { return Value(); }

  Type type() const { return static_cast<Type>(data_.index()); }
  bool is(Type t) const { return type() == t; }
  bool isNumber() const { return is(Type::Int) || is(Type::Float); }

  // Where it was written and its dotted path ("algorithm.popSize"), for messages.
  SourceLocation where;
  std::string path;

  bool asBool() const { return std::get<bool>(expect(Type::Bool)); }
  std::int64_t asInt() const { return std::get<std::int64_t>(expect(Type::Int)); }
  double asFloat() const {  // an integer is accepted where a float is asked for
    if (is(Type::Int)) return static_cast<double>(std::get<std::int64_t>(data_));
    return std::get<double>(expect(Type::Float));
  }
  const std::string& asString() const { return std::get<std::string>(expect(Type::String)); }
  const Items& items() const { return std::get<Items>(expect(Type::List)); }
  const Members& members() const { return std::get<Members>(expect(Type::Group)); }
  Items& items() { expect(Type::List); return std::get<Items>(data_); }
  Members& members() { expect(Type::Group); return std::get<Members>(data_); }

  // Group access. find() returns nullptr for a missing key; the others throw InputError.
  const Value* find(std::string_view key) const {
    for (const auto& [k, v] : members())
      if (k == key) return &v;
    return nullptr;
  }
  const Value& at(std::string_view key) const {
    if (const Value* v = find(key)) return *v;
    throw InputError(where.describe() + ": '" + (path.empty() ? std::string("config") : path) +
                     "' has no setting '" + std::string(key) + "'");
  }
  void set(std::string key, Value value) {
    for (auto& [k, v] : members())
      if (k == key) { v = std::move(value); return; }
    members().emplace_back(std::move(key), std::move(value));
  }

  bool flag(std::string_view key) const { return at(key).asBool(); }
  std::int64_t integer(std::string_view key) const { return at(key).asInt(); }
  double real(std::string_view key) const { return at(key).asFloat(); }
  const std::string& text(std::string_view key) const { return at(key).asString(); }
  std::vector<double> reals(std::string_view key) const {
    std::vector<double> out;
    for (const Value& item : at(key).items()) out.push_back(item.asFloat());
    return out;
  }
  std::vector<std::string> texts(std::string_view key) const {
    std::vector<std::string> out;
    for (const Value& item : at(key).items()) out.push_back(item.asString());
    return out;
  }

  static const char* typeName(Type t) {
    switch (t) {
      case Type::Bool: return "a boolean (true/false)";
      case Type::Int: return "an integer";
      case Type::Float: return "a number";
      case Type::String: return "a string";
      case Type::List: return "a list ( ... ) or array [ ... ]";
      case Type::Group: return "a group { ... }";
    }
    return "?";
  }

 private:
  const std::variant<bool, std::int64_t, double, std::string, Items, Members>& expect(Type t) const {
    if (type() != t && !(t == Type::Float && is(Type::Int)))
      throw InputError(where.describe() + ": '" + path + "' must be " + typeName(t) + ", not " +
                       typeName(type()));
    return data_;
  }
  std::variant<bool, std::int64_t, double, std::string, Items, Members> data_;
};

using Settings = Value;  // a plugin's settings are a group

// One setting a plugin accepts. Its type is its default's type; a list's items must be of
// `item_type`. A Group default is a free-form group the plugin checks itself.
struct SettingSpec {
  std::string key;
  Value default_value;
  std::string description;
  double min = -std::numeric_limits<double>::infinity();  // for numbers, inclusive
  double max = std::numeric_limits<double>::infinity();
  Value::Type item_type = Value::Type::Float;  // for lists
  bool required = false;  // true: there is no default, the user must give it
};

using SettingsSchema = std::vector<SettingSpec>;

// A setting with no default: `example` gives its type.
inline SettingSpec requiredSetting(std::string key, Value example, std::string description) {
  SettingSpec spec{std::move(key), std::move(example), std::move(description)};
  spec.required = true;
  return spec;
}

// A list setting whose items are all of `item_type`.
inline SettingSpec listSetting(std::string key, Value::Type item_type, Value::Items default_items,
                               std::string description) {
  SettingSpec spec{std::move(key), Value(std::move(default_items)), std::move(description)};
  spec.item_type = item_type;
  return spec;
}

// A string setting that names a file or folder, as the user means it: relative to the config
// file it was written in (to the working directory when it came from no file).
inline std::filesystem::path pathBesideConfig(const Value& value) {
  std::filesystem::path path(value.asString());
  if (path.is_absolute() || value.where.file.empty()) return path;
  return std::filesystem::path(value.where.file).parent_path() / path;
}

}  // namespace skillforge
