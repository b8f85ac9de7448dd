#include "core/config_file.hpp"

#include <libconfig.h++>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "core/nearest_name.hpp"

namespace skillforge::kernel {
namespace {

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// A config with its @include lines replaced by the included files' text, as libconfig would
// read it, and where each of its lines came from. SkillForge expands includes itself: Debian's
// libconfig 1.5 prefixes its include folder even to an absolute path, and its errors name
// neither the file it could not open nor the files of a cycle.
struct ExpandedConfig {
  std::string text;
  std::vector<SourceLocation> origin;  // origin[k]: line k + 1 of text

  SourceLocation at(int line) const {
    if (line >= 1 && static_cast<std::size_t>(line) <= origin.size()) return origin[static_cast<std::size_t>(line - 1)];
    return origin.empty() ? SourceLocation{} : SourceLocation{origin.back().file, 0};
  }
};

void expandInto(const std::filesystem::path& file, ExpandedConfig& out, std::vector<std::string>& chain,
                const SourceLocation& included_at) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) {
    if (included_at.file.empty())
      throw InputError(name + ": cannot read the config file (does it exist? is it readable?)");
    throw InputError(included_at.describe() + ": cannot open the included file " + name +
                     " (an @include path is relative to the file that includes it)");
  }
  if (std::find(chain.begin(), chain.end(), name) != chain.end()) {
    std::string cycle;
    for (const std::string& f : chain) cycle += f + " -> ";
    throw InputError(included_at.describe() + ": @include cycle: " + cycle + name + "; remove one of these includes");
  }
  chain.push_back(name);
  static const std::regex include_line(R"re(^\s*@include\s+"([^"]*)"\s*(#.*|//.*)?$)re");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::smatch m;
    if (std::regex_match(line, m, include_line)) {
      std::filesystem::path included(m[1].str());
      if (included.is_relative()) included = file.parent_path() / included;
      expandInto(included, out, chain, {name, number});
      continue;
    }
    out.text += line;
    out.text += '\n';
    out.origin.push_back({name, number});
  }
  chain.pop_back();
}

Value convert(const libconfig::Setting& s, const ExpandedConfig& source, const std::string& path) {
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
        items.push_back(convert(s[i], source, path + "[" + std::to_string(i) + "]"));
      v = Value(std::move(items));
      break;
    }
    case libconfig::Setting::TypeGroup: {
      v = Value::group();
      for (int i = 0; i < s.getLength(); ++i) {
        const std::string key = s[i].getName();
        v.members().emplace_back(key, convert(s[i], source, path.empty() ? key : path + "." + key));
      }
      break;
    }
    default:
      throw InputError(source.at(static_cast<int>(s.getSourceLine())).describe() + ": '" + path +
                       "' has a type SkillForge does not read");
  }
  v.where = source.at(static_cast<int>(s.getSourceLine()));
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
      // A list of lists (sequences) takes a plain value as a list of one.
      const bool sequences = spec.item_type == Value::Type::List;
      const bool item_ok = item.type() == spec.item_type ||
                           (spec.item_type == Value::Type::Float && item.is(Value::Type::Int)) ||
                           (sequences && !item.is(Value::Type::Group));
      if (!item_ok)
        throw InputError(item.where.describe() + ": '" + item.path + "' must be " +
                         (sequences ? "a value or a list ( ... ) of them" : Value::typeName(spec.item_type)) + ", not " +
                         Value::typeName(item.type()));
    }
}

// The first line (1-based) on which a string opens and does not close, or 0.
int lineOfAnOpenString(const std::string& text) {
  int line = 1;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      if (in_string) return line;
      ++line;
      continue;
    }
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '#' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // a comment, to the end of the line
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i) line += text[i] == '\n';
      ++i;
    }
  }
  return in_string ? line : 0;
}

}  // namespace

Settings readConfigFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  ExpandedConfig source;
  std::vector<std::string> chain;
  expandInto(file, source, chain, {});
  libconfig::Config config;
  try {
    config.readString(source.text);
  } catch (const libconfig::ParseException& e) {
    // libconfig reports a string left open where the parse gave up, lines later or at no line:
    // the first line with an odd number of quotes (outside comments) is where it was opened.
    if (const int open = lineOfAnOpenString(source.text); open > 0 && (e.getLine() <= 0 || open <= e.getLine()))
      throw InputError(source.at(open).describe() + ": a string is not closed (a \" is missing on this line)");
    throw InputError(source.at(e.getLine()).describe() + ": " + e.getError() +
                     " (libconfig syntax: key = value; groups { }, lists ( ), arrays [ ])");
  }
  Value root = convert(config.getRoot(), source, "");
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

std::filesystem::path resolveConfigPath(const Value& value) { return pathBesideConfig(value); }

}  // namespace skillforge::kernel
