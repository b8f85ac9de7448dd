#include "objective.hpp"

#include <cmath>

#include "config_file.hpp"
#include "lua_objective.hpp"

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

}  // namespace

double bell(double x, double mu, double sigma2) {
  return std::exp(-(x - mu) * (x - mu) / (2 * sigma2)) / std::sqrt(2 * kPi * sigma2);
}

const char* builtinObjectiveNames() { return "sideKick, forwardKick, distanceKick"; }

ObjectiveFactory objectiveFromConfig(const Settings& config) {
  const Value* script = config.find("objectiveScript");
  const Value* name = config.find("objective");
  if (script && !script->asString().empty() && name && !name->asString().empty())
    throw InputError(name->where.describe() + ": give 'objective' or 'objectiveScript', not both");
  ObjectiveFactory factory;
  if (script && !script->asString().empty()) {
    const std::filesystem::path file = resolveConfigPath(*script);
    factory = [file] { return std::make_unique<LuaObjective>(file); };
  } else if (name && !name->asString().empty()) {
    const std::string& n = name->asString();
    const Value* target = config.find("objectiveTarget");
    const double target_m = target ? target->asFloat() : 0.0;
    BuiltinObjective::Kind kind;
    if (n == "sideKick") kind = BuiltinObjective::Kind::SideKick;
    else if (n == "forwardKick") kind = BuiltinObjective::Kind::ForwardKick;
    else if (n == "distanceKick") kind = BuiltinObjective::Kind::DistanceKick;
    else
      throw InputError(name->where.describe() + ": unknown objective '" + n + "' (built in: " +
                       builtinObjectiveNames() + "; or write one in Lua with objectiveScript)");
    if (kind == BuiltinObjective::Kind::DistanceKick && !(target_m > 0))
      throw InputError(name->where.describe() + ": the distanceKick objective needs objectiveTarget = <distance in m>");
    factory = [kind, target_m] { return std::make_unique<BuiltinObjective>(kind, target_m); };
  } else {
    throw InputError(config.where.describe() + ": a behaviour optimization needs an objective: objectiveScript = "
                     "\"file.lua\" or objective = \"sideKick\" (built in: " + builtinObjectiveNames() + ")");
  }
  factory();  // fails now, before any work, for a script that does not load
  return factory;
}

}  // namespace skillforge::kernel
