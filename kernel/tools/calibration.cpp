#include "tools/calibration.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"
#include "experiment/behaviour_loader.hpp"
#include "experiment/joint_controller.hpp"
#include "skillforge/random.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxRun_s = 30;  // one run of a behaviour longer than this is an error

SettingsSchema calibrationSchema() {
  return {
      {"simulator", Value::group(), pluginGroupHelp(PluginKind::Simulator, "the simulator")},
      {"prepare", Value(""), "a behaviour run right after the beam (relative to the domain file)"},
      {"waitBefore", Value(0.5), "seconds to stand after it", 0, 60},
      {"repetitions", Value(5), "experiments per action (each with its own noise seed)", 1, 1000},
      {"warmup", Value(2), "runs of the action before the measured ones, to reach its steady gait", 0, 100},
      {"runs", Value(10), "measured runs per experiment", 1, 1000},
      {"seed", Value(1), "the noise seed", 0},
      {"controllerGain", Value(20.0), "the joint controller's default kp, 1/s", 0, 1000},
  };
}

struct Accumulator {
  double sum = 0, squares = 0;
  int n = 0;
  void add(double v) { sum += v, squares += v * v, ++n; }
  Measured result() const {
    if (n == 0) return {};
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean))};
  }
};

std::string names(const std::vector<std::size_t>& indices, const PlanningDomain& domain) {
  std::string out = "[";
  for (std::size_t i = 0; i < indices.size(); ++i) out += (i ? ", \"" : "\"") + domain.actions[indices[i]].name + "\"";
  return out + "]";
}

std::string preconditions(const std::vector<Precondition>& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i)
    out += std::string(i ? ", " : "") + (list[i] == Precondition::HasTheBall ? "\"HasTheBall\"" : "\"AlignedWBall\"");
  return out + "]";
}

}  // namespace

std::vector<ActionCalibration> calibrateDomain(const PlanningDomain& domain, PluginRegistry& registry,
                                               const std::optional<Value>& replacement, const std::string& diagnostics_dir) {
  const Settings file = readConfigFile(domain.file);
  Value given = Value::group();
  if (const Value* group = file.find("Calibration")) given = *group;
  const Settings s = applySchema(given, calibrationSchema(), "the Calibration of " + domain.file.string());
  const SelectedPlugin simulator = selectSimulator(registry, s.at("simulator"), replacement);
  LoadedBehaviour prepare;
  if (const Value& p = s.at("prepare"); !p.asString().empty()) prepare = loadBehaviour(registry, resolveConfigPath(p), p);
  const int repetitions = static_cast<int>(s.integer("repetitions")), warmup = static_cast<int>(s.integer("warmup"));
  const int runs = static_cast<int>(s.integer("runs"));
  const std::uint64_t seed = static_cast<std::uint64_t>(s.integer("seed"));
  const double wait_before = s.real("waitBefore");
  JointControllerDefaults gains;
  gains.kp = s.real("controllerGain");

  // One simulator for every experiment: reset() makes each independent of what ran before.
  const auto sim = makeSimulator(*simulator.plugin, SimulatorContext{simulator.settings, seed, diagnostics_dir});
  const double h = sim->cycle_s();
  std::vector<ActionCalibration> out;
  for (std::size_t a = 0; a < domain.actions.size(); ++a) {
    const PlanAction& action = domain.actions[a];
    if (action.behaviour.empty())
      throw InputError(domain.file.string() + ": action '" + action.name + "' has no behaviour to calibrate; add Behaviours = { " +
                       action.name + " = \"....xml\"; ... };");
    Value where(action.behaviour.string());
    where.path = "Behaviours." + action.name;
    const LoadedBehaviour behaviour = loadBehaviour(registry, action.behaviour, where);
    ActionCalibration c;
    c.action = action.name;
    Accumulator time, dx, dy, dtheta;
    for (int r = 0; r < repetitions; ++r) {
      const std::uint64_t experiment_seed = splitMix64(seed ^ splitMix64(a * 1000003 + static_cast<std::uint64_t>(r)));
      JointController controller(gains);
      sim->reset(experiment_seed);
      sim->beamAgent(0, 0, 0);
      sim->placeBall({kFieldHalfLength_m - 1, kFieldHalfWidth_m - 1, kBallRadius_m}, {});  // out of the way
      controller.reset(sim->perception());
      const auto runSkill = [&](Skill& skill) {
        skill.start(sim->perception());
        for (double t = 0; !skill.finished(); t += h) {
          if (t > kMaxRun_s)
            throw InputError(action.behaviour.string() + ": one run of '" + action.name + "' lasts over 30 s; is it one step or cycle?");
          sim->step(controller.command(skill.execute(sim->perception()), sim->perception(), h));
          if (sim->groundTruth().fallen) return false;
        }
        return true;
      };
      if (prepare.model) runSkill(*prepare.build());
      for (double t = h / 2; t < wait_before; t += h) sim->step(controller.hold(sim->perception(), h));
      for (int k = 0; k < warmup + runs; ++k) {
        const GroundTruth before = sim->groundTruth();
        const double t0 = sim->perception().time_s;
        if (!runSkill(*behaviour.build())) {
          ++c.falls;
          break;
        }
        if (k < warmup) continue;
        const GroundTruth after = sim->groundTruth();
        const double heading = before.torso_heading_deg * kPi / 180;
        const double ex = after.torso_position_m.x - before.torso_position_m.x;
        const double ey = after.torso_position_m.y - before.torso_position_m.y;
        time.add(sim->perception().time_s - t0);
        dx.add(ex * std::cos(heading) + ey * std::sin(heading));
        dy.add(-ex * std::sin(heading) + ey * std::cos(heading));
        dtheta.add(std::remainder(after.torso_heading_deg - before.torso_heading_deg, 360.0));
        ++c.runs;
      }
    }
    c.time_s = time.result();
    c.dx_m = dx.result();
    c.dy_m = dy.result();
    c.dtheta_deg = dtheta.result();
    out.push_back(c);
  }
  return out;
}

std::string calibratedDomainText(const PlanningDomain& domain, const std::vector<ActionCalibration>& measured,
                                 const fs::path& out_file) {
  const fs::path out_dir = fs::absolute(out_file).parent_path();
  std::ostringstream o;
  o << std::fixed;
  o << "# Planning domain calibrated by `skillforge calibrate " << fs::proximate(fs::absolute(domain.file), out_dir).string()
    << "`: each action's behaviour chained as a plan chains it,\n"
       "# measured in the frame the agent had as each run began. Time in s, DeltaX/DeltaY in m, DeltaT in degrees;\n"
       "# the comment after each action gives the standard deviations, the measured runs and the falls.\n"
       "ActionsDescription =\n(\n"
       "  /* (ActionName, PreviousActions, Preconditions, Time, DeltaX, DeltaY, DeltaT, DeltaBallX = 0, DeltaBallY = 0) */\n";
  for (std::size_t i = 0; i < domain.actions.size(); ++i) {
    const PlanAction& a = domain.actions[i];
    const ActionCalibration& m = measured.at(i);
    o << "  (\"" << a.name << "\", " << names(a.previous, domain) << ", " << preconditions(a.preconditions) << ", "
      << std::setprecision(3) << std::max(m.time_s.mean, 0.02) << ", " << std::setprecision(4) << m.dx_m.mean << ", "
      << m.dy_m.mean << ", " << std::setprecision(2) << m.dtheta_deg.mean;
    if (a.ball_dx_m != 0 || a.ball_dy_m != 0) o << ", " << std::setprecision(4) << a.ball_dx_m << ", " << a.ball_dy_m;
    o << ")" << (i + 1 < domain.actions.size() ? "," : " ") << "  # std " << std::setprecision(3) << m.time_s.std
      << " s, " << std::setprecision(4) << m.dx_m.std << " m, " << m.dy_m.std << " m, " << std::setprecision(2)
      << m.dtheta_deg.std << " deg; " << m.runs << " runs, " << m.falls << " falls\n";
  }
  o << ");\nBehaviours =\n{\n";
  for (const PlanAction& a : domain.actions)
    o << "  " << a.name << " = \"" << fs::proximate(fs::absolute(a.behaviour), out_dir).generic_string() << "\";\n";
  o << "};\n";
  return o.str();
}

}  // namespace skillforge::kernel
