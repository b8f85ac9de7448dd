#include "config_file.hpp"

#include <libconfig.h++>

#include <cmath>
#include <sstream>

#include "nearest_name.hpp"

namespace skillforge::kernel {
namespace {

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The file a setting was read from: an @include'd file's settings name it (libconfig gives its
// name as written, relative to the including file's folder), so their lines and relative paths
// are right.
std::string sourceFile(const libconfig::Setting& s, const std::string& file) {
  const char* source = s.getSourceFile();
  if (!source || file == source) return file;
  const std::filesystem::path included(source);
  if (included.is_absolute()) return included.string();
  return (std::filesystem::path(file).parent_path() / included).string();
}

Value convert(const libconfig::Setting& s, const std::string& file, const std::string& path) {
  Value v;
  switch (s.getType()) {
    case libconfig::Setting::TypeInt:  // libconfig converts an Int only to int, not long long
      v = Value(static_cast<std::int64_t>(static_cast<int>(s)));
      break;
    case libconfig::Setting::TypeInt64:
      v = Value(static_cast<std::int64_t>(static_cast<long long>(s)));
      break;
    case libconfig::Setting::TypeFloat:
      v = Value(static_cast<double>(s));
      break;
    case libconfig::Setting::TypeBoolean:
      v = Value(static_cast<bool>(s));
      break;
    case libconfig::Setting::TypeString:
      v = Value(std::string(static_cast<const char*>(s)));
      break;
    case libconfig::Setting::TypeArray:
    case libconfig::Setting::TypeList: {
      Value::Items items;
      for (int i = 0; i < s.getLength(); ++i)
        items.push_back(convert(s[i], file, path + "[" + std::to_string(i) + "]"));
      v = Value(std::move(items));
      break;
    }
    case libconfig::Setting::TypeGroup: {
      v = Value::group();
      for (int i = 0; i < s.getLength(); ++i) {
        const std::string key = s[i].getName();
        v.members().emplace_back(key, convert(s[i], file, path.empty() ? key : path + "." + key));
      }
      break;
    }
    default:
      throw InputError(file + ":" + std::to_string(s.getSourceLine()) + ": '" + path +
                       "' has a type SkillForge does not read");
  }
  v.where = {sourceFile(s, file), static_cast<int>(s.getSourceLine())};
  v.path = path;
  return v;
}

void checkType(const Value& value, const SettingSpec& spec) {
  const Value::Type want = spec.default_value.type();
  const bool number_ok = want == Value::Type::Float && value.is(Value::Type::Int);
  if (value.type() != want && !number_ok)
    throw InputError(value.where.describe() + ": '" + value.path + "' must be " +
                     Value::typeName(want) + ", not " + Value::typeName(value.type()) + " (" +
                     spec.description + ")");
  if (value.isNumber()) {
    const double x = value.asFloat();
    if (!(x >= spec.min && x <= spec.max))
      throw InputError(value.where.describe() + ": '" + value.path + "' is " + formatNumber(x) +
                       ", outside [" + formatNumber(spec.min) + ", " + formatNumber(spec.max) +
                       "] (" + spec.description + ")");
  }
  if (value.is(Value::Type::List))
    for (const Value& item : value.items()) {
      const bool item_ok = item.type() == spec.item_type ||
                           (spec.item_type == Value::Type::Float && item.is(Value::Type::Int));
      if (!item_ok)
        throw InputError(item.where.describe() + ": '" + item.path + "' must be " +
                         Value::typeName(spec.item_type) + ", not " +
                         Value::typeName(item.type()));
    }
}

}  // namespace

Settings readConfigFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  libconfig::Config config;
  // @include "other.cfg" is relative to the including file, like every path in a config.
  const std::string folder = file.parent_path().empty() ? "." : file.parent_path().string();
  config.setIncludeDir(folder.c_str());
  try {
    config.readFile(name.c_str());
  } catch (const libconfig::FileIOException&) {
    throw InputError(name + ": cannot read the config file (does it exist? is it readable?)");
  } catch (const libconfig::ParseException& e) {
    throw InputError(name + ":" + std::to_string(e.getLine()) + ": " + e.getError() +
                     " (libconfig syntax: key = value; groups { }, lists ( ), arrays [ ])");
  }
  Value root = convert(config.getRoot(), name, "");
  root.where = {name, 0};
  return root;
}

Settings applySchema(const Settings& given, const SettingsSchema& schema, const std::string& owner) {
  std::vector<std::string> known;
  for (const auto& spec : schema) known.push_back(spec.key);

  for (const auto& [key, value] : given.members()) {
    bool is_known = false;
    for (const auto& spec : schema) is_known = is_known || spec.key == key;
    if (is_known) continue;
    const std::string near = nearestName(key, known);
    throw InputError(value.where.describe() + ": unknown setting '" + value.path + "' for " +
                     owner + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                     " (known: " + joinNames(known) + ")");
  }

  Settings out = Value::group();
  out.where = given.where;
  out.path = given.path;
  for (const auto& spec : schema) {
    if (const Value* value = given.find(spec.key)) {
      checkType(*value, spec);
      out.set(spec.key, *value);
    } else if (spec.required) {
      throw InputError(given.where.describe() + ": " + owner + " needs '" +
                       (given.path.empty() ? spec.key : given.path + "." + spec.key) + "' (" +
                       spec.description + ")");
    } else {
      Value fallback = spec.default_value;
      fallback.where = {};
      fallback.path = given.path.empty() ? spec.key : given.path + "." + spec.key;
      out.set(spec.key, std::move(fallback));
    }
  }
  return out;
}

std::filesystem::path resolveConfigPath(const Value& value) {
  std::filesystem::path path(value.asString());
  if (path.is_absolute() || value.where.file.empty()) return path;
  return std::filesystem::path(value.where.file).parent_path() / path;
}

}  // namespace skillforge::kernel
