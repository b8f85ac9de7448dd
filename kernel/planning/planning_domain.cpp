#include "planning/planning_domain.hpp"

#include <cmath>
#include <sstream>

#include "core/config_file.hpp"
#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

std::string at(const Value& v) { return v.where.describe(); }

double number(const Value& v, const char* what) {
  if (!v.isNumber()) throw InputError(at(v) + ": " + what + " must be a number");
  const double x = v.asFloat();
  if (!std::isfinite(x)) throw InputError(at(v) + ": " + what + " is not a finite number");
  return x;
}

std::vector<std::string> names(const Value& v, const char* what) {
  if (!v.is(Value::Type::List)) throw InputError(at(v) + ": " + what + " must be a list of names [\"...\"]");
  std::vector<std::string> out;
  for (const Value& item : v.items()) {
    if (!item.is(Value::Type::String)) throw InputError(at(item) + ": " + what + " must hold names in quotes");
    out.push_back(item.asString());
  }
  return out;
}

}  // namespace

const char* preconditionNames() { return "AlignedWBall, HasTheBall"; }

std::size_t PlanningDomain::index(const std::string& name) const {
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (actions[i].name == name) return i;
  return SIZE_MAX;
}

PlanningDomain PlanningDomain::read(const std::filesystem::path& file) {
  const Settings config = readConfigFile(file);
  const Value* list = config.find("ActionsDescription");
  if (!list)
    throw InputError(file.string() + ": a planning domain needs ActionsDescription = ( (\"Name\", [], [], time, dx, dy, dtheta), ... );");
  if (!list->is(Value::Type::List) || list->items().empty())
    throw InputError(at(*list) + ": ActionsDescription must be a non-empty list of actions ( ... )");
  PlanningDomain domain;
  domain.file = file;
  std::vector<std::vector<std::string>> previous_names;
  std::vector<const Value*> previous_values;
  for (const Value& entry : list->items()) {
    if (!entry.is(Value::Type::List) || (entry.items().size() != 7 && entry.items().size() != 9))
      throw InputError(at(entry) + ": an action is (ActionName, PreviousActions, Preconditions, Time, DeltaX, DeltaY, "
                                   "DeltaT[, DeltaBallX, DeltaBallY])");
    const auto& f = entry.items();
    if (!f[0].is(Value::Type::String)) throw InputError(at(f[0]) + ": ActionName must be a name in quotes");
    PlanAction a;
    a.name = f[0].asString();
    if (domain.index(a.name) != SIZE_MAX) throw InputError(at(f[0]) + ": action '" + a.name + "' is defined twice");
    previous_names.push_back(names(f[1], "PreviousActions"));
    previous_values.push_back(&f[1]);
    for (const std::string& p : names(f[2], "Preconditions")) {
      if (p == "HasTheBall") a.preconditions.push_back(Precondition::HasTheBall);
      else if (p == "AlignedWBall") a.preconditions.push_back(Precondition::AlignedWBall);
      else
        throw InputError(at(f[2]) + ": unknown precondition '" + p + "' (known: " + preconditionNames() + ")");
    }
    a.time_s = number(f[3], "Time");
    if (a.time_s <= 0 || a.time_s > 3600) throw InputError(at(f[3]) + ": Time must be positive and at most 3600 (seconds)");
    // One action moves the agent or the ball within the field (30 m), turns it at most a circle:
    // anything more is a typo, which would make the planner find nothing and say so only as "no plan".
    const auto bounded = [&](const Value& v, const char* what, double limit, const char* unit) {
      const double x = number(v, what);
      if (!(std::abs(x) <= limit)) {
        std::ostringstream text;
        text << at(v) << ": " << what << " = " << x << " is beyond +-" << limit << " " << unit << " for one action";
        throw InputError(text.str());
      }
      return x;
    };
    a.dx_m = bounded(f[4], "DeltaX", 30, "m");
    a.dy_m = bounded(f[5], "DeltaY", 30, "m");
    a.dtheta_deg = bounded(f[6], "DeltaT", 360, "degrees");
    if (f.size() == 9) {
      a.ball_dx_m = bounded(f[7], "DeltaBallX", 30, "m");
      a.ball_dy_m = bounded(f[8], "DeltaBallY", 30, "m");
    }
    domain.actions.push_back(std::move(a));
  }
  for (std::size_t i = 0; i < domain.actions.size(); ++i)
    for (const std::string& p : previous_names[i]) {
      const std::size_t k = domain.index(p);
      if (k == SIZE_MAX) {
        std::string known;
        for (const auto& a : domain.actions) known += (known.empty() ? "" : ", ") + a.name;
        throw InputError(at(*previous_values[i]) + ": PreviousActions names an unknown action '" + p + "' (the actions: " +
                         known + ")");
      }
      domain.actions[i].previous.push_back(k);
    }
  if (const Value* behaviours = config.find("Behaviours")) {
    if (!behaviours->is(Value::Type::Group))
      throw InputError(at(*behaviours) + ": Behaviours must be a group { ActionName = \"file.xml\"; ... }");
    for (const auto& [name, value] : behaviours->members()) {
      const std::size_t k = domain.index(name);
      if (k == SIZE_MAX) throw InputError(at(value) + ": Behaviours names '" + name + "', which is no action of the domain");
      if (!value.is(Value::Type::String)) throw InputError(at(value) + ": Behaviours." + name + " must be a file name in quotes");
      domain.actions[k].behaviour = resolveConfigPath(value);
    }
  }
  return domain;
}

}  // namespace skillforge::kernel
