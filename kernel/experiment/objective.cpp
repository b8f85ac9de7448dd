#include "experiment/objective.hpp"

#include <algorithm>
#include <cmath>

#include "core/config_file.hpp"
#include "core/nearest_name.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"
#include "experiment/lua_objective.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The thesis's kick objectives, on the ball's displacement and the behaviour's duration. A kick
// after which the robot fell scores 0: it is of no use in a game.
class BuiltinObjective final : public Objective {
 public:
  enum class Kind { SideKick, ForwardKick, DistanceKick };
  BuiltinObjective(Kind kind, double target_m) : kind_(kind), target_m_(target_m) {}

  double score(const ExperimentData& d) override {
    if (d.fell) return 0.0;
    const double x = d.ball_displacement_m.x, y = d.ball_displacement_m.y;
    const double dt = std::max(d.behaviour_duration_s, 1e-3);
    switch (kind_) {
      case Kind::SideKick: return y * y * y * bell(x) / dt;                           // eq. 3.1
      case Kind::ForwardKick: return x * x * x * bell(y) / dt;                        // eq. 3.3
      case Kind::DistanceKick: return std::pow(bell(x, target_m_), 2) * bell(y) / dt;  // eq. 3.4
    }
    return 0.0;
  }

 private:
  Kind kind_;
  double target_m_;
};

bool isBuiltin(const std::string& name) {
  return name == "sideKick" || name == "forwardKick" || name == "distanceKick";
}

// An objective plugin's score of the experiment, the kernel's data handed over as the SDK's.
class PluginObjective final : public Objective {
 public:
  explicit PluginObjective(std::unique_ptr<skillforge::Objective> inner) : inner_(std::move(inner)) {}
  double score(const ExperimentData& d) override { return inner_->score(d); }  // the outcome, without why it failed

 private:
  std::unique_ptr<skillforge::Objective> inner_;
};

}  // namespace

double bell(double x, double mu, double sigma2) {
  return std::exp(-(x - mu) * (x - mu) / (2 * sigma2)) / std::sqrt(2 * kPi * sigma2);
}

const char* builtinObjectiveNames() { return "sideKick, forwardKick, distanceKick"; }

ObjectiveFactory objectiveFromConfig(const Settings& config, PluginRegistry& registry) {
  const Value* script = config.find("objectiveScript");
  const Value* group = config.find("objective");
  const Value* name = group && group->is(Value::Type::Group) ? group->find("name") : nullptr;
  const bool named = name && name->is(Value::Type::String) && !name->asString().empty();
  if (script && !script->asString().empty() && named)
    throw InputError(name->where.describe() + ": give 'objective' or 'objectiveScript', not both");
  ObjectiveFactory factory;
  if (script && !script->asString().empty()) {
    const std::filesystem::path file = resolveConfigPath(*script);
    factory = [file] { return std::make_unique<LuaObjective>(file); };
  } else if (named && isBuiltin(name->asString())) {
    if (group->members().size() > 1)
      throw InputError(group->where.describe() + ": the built-in objective '" + name->asString() +
                       "' takes no settings (distanceKick's target is objectiveTarget)");
    const std::string& n = name->asString();
    const Value* target = config.find("objectiveTarget");
    const double target_m = target ? target->asFloat() : 0.0;
    const BuiltinObjective::Kind kind = n == "sideKick"      ? BuiltinObjective::Kind::SideKick
                                        : n == "forwardKick" ? BuiltinObjective::Kind::ForwardKick
                                                             : BuiltinObjective::Kind::DistanceKick;
    if (kind == BuiltinObjective::Kind::DistanceKick && !(target_m > 0))
      throw InputError(name->where.describe() + ": the distanceKick objective needs objectiveTarget = <distance in m>");
    factory = [kind, target_m] { return std::make_unique<BuiltinObjective>(kind, target_m); };
  } else if (named) {
    const auto plugins = registry.namesOf(PluginKind::Objective);
    if (std::find(plugins.begin(), plugins.end(), name->asString()) == plugins.end())
      throw InputError(name->where.describe() + ": unknown objective '" + name->asString() + "' (built in: " +
                       builtinObjectiveNames() + (plugins.empty() ? "" : "; plugins: " + joinNames(plugins)) +
                       "; or write one in Lua with objectiveScript)");
    const SelectedPlugin plugin = selectPlugin(registry, PluginKind::Objective, *group);
    factory = [plugin] { return std::make_unique<PluginObjective>(makeObjective(*plugin.plugin, ObjectiveContext{plugin.settings})); };
  } else {
    throw InputError(config.where.describe() + ": a behaviour optimization needs an objective: objectiveScript = "
                     "\"file.lua\" or objective = \"sideKick\" (built in: " + builtinObjectiveNames() + ")");
  }
  factory();  // fails now, before any work, for a script that does not load
  return factory;
}

}  // namespace skillforge::kernel
