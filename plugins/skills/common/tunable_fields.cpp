#include "tunable_fields.hpp"

#include <algorithm>
#include <set>

#include <skillforge/error.hpp>
#include <skillforge/joints.hpp>
#include <skillforge/world.hpp>

namespace skillforge::skills {
namespace {

// Whether one letter added, dropped or changed turns a into b (sgn -> sign).
bool oneEditApart(const std::string& a, const std::string& b) {
  if (a.size() > b.size()) return oneEditApart(b, a);
  if (b.size() - a.size() > 1) return false;
  std::size_t i = 0;
  while (i < a.size() && a[i] == b[i]) ++i;
  if (a.size() == b.size()) return a.compare(i + (i < a.size()), std::string::npos, b, i + (i < b.size()), std::string::npos) == 0;
  return a.compare(i, std::string::npos, b, i + 1, std::string::npos) == 0;
}

int jointOrThrow(const Value& v) {
  if (const auto index = jointIndex(v.asString())) return static_cast<int>(*index);
  throw InputError(v.where.describe() + ": '" + v.path + "' names unknown joint '" + v.asString() +
                   "'; valid joints: " + validJointNames());
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

SettingsSchema TunableSelection::schema(const std::string& segment_key) {
  return {
      listSetting(segment_key, Value::Type::String, {}, "the " + segment_key + " to optimize, by name (empty: all)"),
      listSetting("joints", Value::Type::String, {}, "the joints whose values to optimize (empty: all)"),
      listSetting("fixed", Value::Type::String, {}, "values kept as they are, as \"segment.key\" (\"kick.rlj4\", \"kick.delta\")"),
      listSetting("symmetry", Value::Type::Group, {},
                  "( { joint = \"rlj2\"; mirrors = \"llj2\"; sign = -1.0; }, ... ): joint = sign * mirrored joint"),
      {"optimizeAngles", Value(true), "optimize joint angles (and a pattern's amplitude and offset)"},
      {"optimizeDurations", Value(true), "optimize durations (slot deltas, step timeouts, periods)"},
      {"angleWindow", Value(180.0), "an angle may move at most this far from its hand-made value (deg); joint limits always apply", 0, 360},
      {"minDuration", Value(kAgentCycle_s), "lower bound of every duration (s): below one agent cycle a segment cannot run", 0.0, 100},
      {"maxDuration", Value(2.0), "upper bound of every duration (s)", 0.0, 1000},
  };
}

TunableSelection::TunableSelection(std::vector<TunableField> fields, const Settings& settings,
                                   const std::string& segment_key, const std::string& behaviour_file)
    : fields_(std::move(fields)) {
  std::set<std::string> segment_names;
  for (const auto& f : fields_) segment_names.insert(f.segment);

  const std::vector<std::string> segments = settings.texts(segment_key);
  for (const Value& v : settings.at(segment_key).items())
    if (!segment_names.count(v.asString())) {
      std::string known;
      for (const auto& n : segment_names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(v.where.describe() + ": '" + v.path + "' names '" + v.asString() + "', which " +
                       behaviour_file + " does not have (it has: " + known + ")");
    }

  std::vector<int> joints;
  for (const Value& v : settings.at("joints").items()) {
    const int j = jointOrThrow(v);
    const bool used = std::any_of(fields_.begin(), fields_.end(), [&](const TunableField& f) { return f.joint == j; });
    if (!used)
      throw InputError(v.where.describe() + ": '" + v.path + "' names joint '" + v.asString() + "', which " +
                       behaviour_file + " never moves");
    joints.push_back(j);
  }

  const std::vector<std::string> fixed = settings.texts("fixed");
  for (const Value& v : settings.at("fixed").items()) {
    const bool exists = std::any_of(fields_.begin(), fields_.end(), [&](const TunableField& f) {
      return f.segment + "." + f.key == v.asString() ||
             (f.joint >= 0 && f.segment + "." + std::string(kJoints[f.joint].alias) == v.asString());
    });
    if (!exists)
      throw InputError(v.where.describe() + ": '" + v.path + "' names '" + v.asString() + "', which is no value of " +
                       behaviour_file + " (write \"segment.key\", e.g. \"" + fields_.front().segment + "." +
                       fields_.front().key + "\")");
  }

  std::vector<Mirror> mirrors;
  for (const Value& group : settings.at("symmetry").items()) {
    for (const auto& [key, value] : group.members())
      if (key != "joint" && key != "mirrors" && key != "sign") {
        std::string hint;
        for (const char* known : {"joint", "mirrors", "sign"})
          if (oneEditApart(key, known)) hint = std::string("; did you mean '") + known + "'?";
        throw InputError(value.where.describe() + ": unknown setting '" + value.path + "' in a symmetry" + hint +
                         " (known: joint, mirrors, sign)");
      }
    const Value* sign = group.find("sign");
    if (sign && !sign->isNumber())
      throw InputError(sign->where.describe() + ": '" + sign->path + "' must be a number (1 or -1)");
    mirrors.push_back({jointOrThrow(group.at("joint")), jointOrThrow(group.at("mirrors")), sign ? sign->asFloat() : -1.0});
  }

  const bool angles = settings.flag("optimizeAngles"), durations = settings.flag("optimizeDurations");
  const double window = settings.real("angleWindow");
  const double min_duration = settings.real("minDuration"), max_duration = settings.real("maxDuration");
  if (!(min_duration < max_duration))
    throw InputError(settings.at("maxDuration").where.describe() + ": maxDuration must exceed minDuration");

  auto isFixed = [&](const TunableField& f) {
    return contains(fixed, f.segment + "." + f.key) ||
           (f.joint >= 0 && contains(fixed, f.segment + "." + std::string(kJoints[f.joint].alias)));
  };

  leader_of_field_.assign(fields_.size(), -1);
  sign_of_field_.assign(fields_.size(), 1.0);
  for (const Mirror& m : mirrors) {
    int paired = 0;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      if (fields_[i].joint != m.joint) continue;
      for (std::size_t k = 0; k < fields_.size(); ++k)
        if (fields_[k].joint == m.leader && fields_[k].group == fields_[i].group && fields_[k].role == fields_[i].role) {
          leader_of_field_[i] = static_cast<int>(k);
          sign_of_field_[i] = fields_[i].mirror_sign ? m.sign : 1.0;
          ++paired;
        }
    }
    if (paired == 0)
      throw InputError(settings.at("symmetry").where.describe() + ": the symmetry " +
                       std::string(kJoints[m.joint].name) + " = " + std::to_string(m.sign) + " * " +
                       std::string(kJoints[m.leader].name) + " pairs nothing: " + behaviour_file +
                       " never moves both in the same segment");
  }

  parameter_of_field_.assign(fields_.size(), -1);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const TunableField& f = fields_[i];
    const bool segment_ok = segments.empty() || contains(segments, f.segment);
    const bool joint_ok = f.joint < 0 || joints.empty() || std::find(joints.begin(), joints.end(), f.joint) != joints.end();
    const bool kind_ok = f.kind == ParameterKind::Duration ? durations : angles;
    if (!segment_ok || !joint_ok || !kind_ok || isFixed(f) || leader_of_field_[i] >= 0) continue;
    ParameterSpec p{f.segment + "." + f.key, f.value, f.lower, f.upper, f.kind};
    if (f.kind == ParameterKind::Duration) {
      p.lower = std::max(p.lower, min_duration);
      p.upper = std::min(p.upper, max_duration);
    } else if (f.role == "angle" || f.role == "offset") {
      p.lower = std::max(p.lower, f.value - window);
      p.upper = std::min(p.upper, f.value + window);
    }
    // A behaviour runs as written: a slot longer than maxDuration (or shorter than minDuration)
    // widens its own range instead of being cut to it without a word.
    p.lower = std::min(p.lower, p.initial);
    p.upper = std::max(p.upper, p.initial);
    parameter_of_field_[i] = static_cast<int>(space_.size());
    space_.push_back(p);
  }
}

std::vector<double> TunableSelection::apply(const ParameterVector& values) const {
  if (values.size() != space_.size())
    throw InputError("a parameter vector of " + std::to_string(values.size()) + " values for a behaviour of " +
                     std::to_string(space_.size()) + " parameters");
  std::vector<double> out(fields_.size());
  for (std::size_t i = 0; i < fields_.size(); ++i)
    out[i] = parameter_of_field_[i] >= 0 ? values[parameter_of_field_[i]] : fields_[i].value;
  for (std::size_t i = 0; i < fields_.size(); ++i)
    if (leader_of_field_[i] >= 0) {
      const TunableField& f = fields_[i];
      out[i] = std::clamp(sign_of_field_[i] * out[leader_of_field_[i]], f.lower, f.upper);
    }
  return out;
}

}  // namespace skillforge::skills
