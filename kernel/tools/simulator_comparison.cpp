#include "core/settings_json.hpp"
#include "tools/simulator_comparison.hpp"

#include <cmath>
#include <limits>

#include "core/config_file.hpp"
#include "core/plugin_selection.hpp"
#include "experiment/experiment_json.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A ball that moved less than this has no direction to speak of.
constexpr double kBallMoved_m = 0.01;

template <typename T>
double meanOf(const std::vector<T>& of, double T::*field) {
  double sum = 0;
  for (const T& item : of) sum += item.*field;
  return sum / double(of.size());
}

// The mean direction of angles (a plain mean of 170 and -170 would point backward), of those
// there are (a ball that did not move has none).
template <typename T>
double circularMeanDeg(const std::vector<T>& of, double T::*field) {
  double s = 0, c = 0;
  bool any = false;
  for (const T& item : of)
    if (std::isfinite(item.*field)) s += std::sin(item.*field * kDeg), c += std::cos(item.*field * kDeg), any = true;
  return any ? std::atan2(s, c) / kDeg : kNaN;
}

SideNumbers meanOf(const std::vector<SideNumbers>& of) {
  SideNumbers m;
  for (double SideNumbers::*field : {&SideNumbers::ball_distance_m, &SideNumbers::fell, &SideNumbers::agent_dx_m,
                                     &SideNumbers::agent_dy_m, &SideNumbers::agent_turn_deg,
                                     &SideNumbers::behaviour_duration_s})
    m.*field = meanOf(of, field);
  m.ball_direction_deg = circularMeanDeg(of, &SideNumbers::ball_direction_deg);
  return m;
}

Differences meanOf(const std::vector<Differences>& of) {
  Differences m;
  for (double Differences::*field : {&Differences::ball_distance_m, &Differences::falls_agree, &Differences::agent_dx_m,
                                     &Differences::agent_dy_m, &Differences::agent_turn_deg,
                                     &Differences::behaviour_duration_s, &Differences::joint_angle_rms_deg,
                                     &Differences::torso_height_rms_m})
    m.*field = meanOf(of, field);
  m.ball_direction_deg = circularMeanDeg(of, &Differences::ball_direction_deg);
  double cycles = 0;
  for (const Differences& d : of) cycles += double(d.cycles_compared);
  m.cycles_compared = static_cast<std::size_t>(std::lround(cycles / double(of.size())));
  for (std::size_t j = 0; j < kJointCount; ++j) {
    double sum = 0;
    for (const Differences& d : of) sum += d.joint_angle_rms_per_joint_deg[j];
    m.joint_angle_rms_per_joint_deg[j] = sum / double(of.size());
  }
  return m;
}

nlohmann::ordered_json toJson(const ComparedSimulator& s) {
  return {{"name", s.name}, {"file", s.file}, {"label", s.label()}, {"settings", settingsJson(s.settings)}};
}

// A mean has rates where an experiment has yes or no.
nlohmann::ordered_json toJson(const SideNumbers& n) {
  return {{"ball_distance_m", n.ball_distance_m},
          {"ball_direction_deg", n.ball_direction_deg},
          {"fall_rate", n.fell},
          {"agent_displacement_m", {{"x", n.agent_dx_m}, {"y", n.agent_dy_m}}},
          {"agent_turn_deg", n.agent_turn_deg},
          {"behaviour_duration_s", n.behaviour_duration_s}};
}

nlohmann::ordered_json toJson(const ExperimentOutcome& data, std::size_t cycles) {
  nlohmann::ordered_json out = kernel::toJson(data);
  const SideNumbers n = SideNumbers::of(data);
  out["ball_distance_m"] = n.ball_distance_m;
  out["ball_direction_deg"] = n.ball_direction_deg;
  out["cycles"] = cycles;
  return out;
}

nlohmann::ordered_json toJson(const Differences& d, bool of_mean) {
  nlohmann::ordered_json out = {{"ball_distance_m", d.ball_distance_m}, {"ball_direction_deg", d.ball_direction_deg}};
  if (of_mean) out["falls_agree_rate"] = d.falls_agree;
  else out["falls_agree"] = d.falls_agree != 0;
  out["agent_displacement_m"] = {{"x", d.agent_dx_m}, {"y", d.agent_dy_m}};
  out["agent_turn_deg"] = d.agent_turn_deg;
  out["behaviour_duration_s"] = d.behaviour_duration_s;
  if (!of_mean) out["cycles_compared"] = d.cycles_compared;
  out["joint_angle_rms_deg"] = d.joint_angle_rms_deg;
  const std::size_t worst = d.worstJoint();
  out["worst_joint"] = {{"name", kJoints[worst].name}, {"alias", kJoints[worst].alias},
                        {"rms_deg", d.joint_angle_rms_per_joint_deg[worst]}};
  nlohmann::ordered_json per_joint = nlohmann::ordered_json::object();
  for (std::size_t j = 0; j < kJointCount; ++j) per_joint[std::string(kJoints[j].name)] = d.joint_angle_rms_per_joint_deg[j];
  out["joint_angle_rms_per_joint_deg"] = per_joint;
  out["torso_height_rms_m"] = d.torso_height_rms_m;
  return out;
}

ComparedSimulator describe(const ExperimentSetup& setup, const std::string& file) {
  return {setup.simulatorPlugin().plugin->info().name, file, setup.simulatorPlugin().settings};
}

}  // namespace

SideNumbers SideNumbers::of(const ExperimentOutcome& d) {
  SideNumbers n;
  n.ball_distance_m = std::hypot(d.ball_displacement_m.x, d.ball_displacement_m.y);
  n.ball_direction_deg = n.ball_distance_m < kBallMoved_m ? kNaN
                                                          : std::atan2(d.ball_displacement_m.y, d.ball_displacement_m.x) / kDeg;
  n.fell = d.fell ? 1 : 0;
  n.agent_dx_m = d.agent_displacement_m.x;
  n.agent_dy_m = d.agent_displacement_m.y;
  n.agent_turn_deg = d.agent_turn_deg;
  n.behaviour_duration_s = d.behaviour_duration_s;
  return n;
}

Differences::Differences() : joint_angle_rms_deg(kNaN), torso_height_rms_m(kNaN) {
  joint_angle_rms_per_joint_deg.fill(kNaN);
}

std::size_t Differences::worstJoint() const {
  std::size_t worst = 0;
  for (std::size_t j = 1; j < kJointCount; ++j)
    if (joint_angle_rms_per_joint_deg[j] > joint_angle_rms_per_joint_deg[worst]) worst = j;
  return worst;
}

Differences compareRecordings(const ExperimentRecording& a, const ExperimentRecording& b) {
  Differences d;
  const SideNumbers na = SideNumbers::of(a.data), nb = SideNumbers::of(b.data);
  d.ball_distance_m = nb.ball_distance_m - na.ball_distance_m;
  d.ball_direction_deg = std::remainder(nb.ball_direction_deg - na.ball_direction_deg, 360.0);
  d.falls_agree = a.data.fell == b.data.fell ? 1 : 0;
  d.agent_dx_m = nb.agent_dx_m - na.agent_dx_m;
  d.agent_dy_m = nb.agent_dy_m - na.agent_dy_m;
  d.agent_turn_deg = nb.agent_turn_deg - na.agent_turn_deg;
  d.behaviour_duration_s = nb.behaviour_duration_s - na.behaviour_duration_s;

  const std::size_t n = std::min(a.truth.size(), b.truth.size());
  d.cycles_compared = n;
  if (n == 0) return d;
  double all = 0, height = 0;
  JointAngles per_joint{};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const double e = b.joint_angle_deg[i][j] - a.joint_angle_deg[i][j];
      per_joint[j] += e * e;
      all += e * e;
    }
    const double e = b.truth[i].torso_position_m.z - a.truth[i].torso_position_m.z;
    height += e * e;
  }
  d.joint_angle_rms_deg = std::sqrt(all / double(n * kJointCount));
  for (std::size_t j = 0; j < kJointCount; ++j) d.joint_angle_rms_per_joint_deg[j] = std::sqrt(per_joint[j] / double(n));
  d.torso_height_rms_m = std::sqrt(height / double(n));
  return d;
}

bool ComparisonReport::anyFailed() const {
  for (const auto& e : experiments)
    if (e.failed()) return true;
  return false;
}

ComparisonMean ComparisonReport::mean() const {
  std::vector<SideNumbers> side_a, side_b;
  std::vector<Differences> difference;
  for (const auto& e : experiments)
    if (!e.failed()) {
      side_a.push_back(SideNumbers::of(e.a));
      side_b.push_back(SideNumbers::of(e.b));
      difference.push_back(e.difference);
    }
  ComparisonMean m;
  m.experiments = static_cast<int>(difference.size());
  if (difference.empty()) return m;
  m.a = meanOf(side_a);
  m.b = meanOf(side_b);
  m.difference = meanOf(difference);
  return m;
}

nlohmann::ordered_json toJson(const ComparisonReport& r) {
  nlohmann::ordered_json experiments = nlohmann::ordered_json::array();
  int failed = 0;
  for (const auto& e : r.experiments) {
    failed += e.failed() ? 1 : 0;
    experiments.push_back({{"experiment", e.index},
                           {"seed", e.seed},
                           {"failed", e.failed()},
                           {"a", toJson(e.a, e.cycles_a)},
                           {"b", toJson(e.b, e.cycles_b)},
                           {"difference", toJson(e.difference, false)}});
  }
  const ComparisonMean m = r.mean();
  nlohmann::ordered_json mean = {{"experiments", m.experiments}, {"a", nullptr}, {"b", nullptr}, {"difference", nullptr}};
  if (m.experiments > 0) {
    mean["a"] = toJson(m.a);
    mean["b"] = toJson(m.b);
    mean["difference"] = toJson(m.difference, true);
  }
  return {{"config", r.config}, {"seed", r.seed},       {"a", toJson(r.a)},          {"b", toJson(r.b)},
          {"failed", failed},   {"experiments", experiments}, {"mean", mean}};
}

SimulatorComparison::SimulatorComparison(const std::filesystem::path& config_file, PluginRegistry& registry,
                                         std::optional<std::uint64_t> seed,
                                         const std::vector<std::string>& simulator_files,
                                         const std::optional<std::filesystem::path>& behaviour)
    : config_(config_file.string()) {
  if (simulator_files.empty() || simulator_files.size() > 2)
    throw InputError("compare needs --simulator FILE (the simulator to set against the config's, e.g. "
                     "configs/simulation/simspark.cfg), or --simulator A --simulator B; " +
                     std::to_string(simulator_files.size()) + " given");
  // RunJob would read a plan or a benchmark config as a run config without a behaviour: say
  // what the file is instead.
  const Settings given = readConfigFile(config_file);
  const std::string need = ": compare needs a run config (simulator, behaviour, experiment), ";
  if (const Value* domain = given.find("domain"))
    throw InputError(domain->where.describe() + need + "and this is a plan config (it has 'domain'); " +
                     "`skillforge plan --execute --simulator FILE` runs a plan on another simulator");
  if (const Value* problem = given.find("problem"))
    throw InputError(problem->where.describe() + need +
                     "and this is an optimize config of a benchmark problem (it has 'problem'), which runs no simulator");

  std::optional<Value> group_a;
  if (simulator_files.size() == 2) group_a = readSimulatorFile(simulator_files.front());
  const Value group_b = readSimulatorFile(simulator_files.back());
  job_a_ = std::make_unique<RunJob>(config_file, registry, seed, ExperimentOverrides{group_a, behaviour, {}});
  job_b_ = std::make_unique<RunJob>(config_file, registry, seed, ExperimentOverrides{group_b, behaviour, {}});
  a_ = describe(job_a_->setup(), group_a ? simulator_files.front() : config_);
  b_ = describe(job_b_->setup(), simulator_files.back());
}

SimulatorComparison::~SimulatorComparison() = default;

std::string SimulatorComparison::behaviourName() const { return job_a_->setup().behaviour().behaviourName(); }

int SimulatorComparison::experiments() const { return job_a_->setup().experimentsPerEvaluation(); }

void SimulatorComparison::setDiagnosticsDir(const std::filesystem::path& dir) {
  job_a_->setup().setDiagnosticsDir(dir);
  job_b_->setup().setDiagnosticsDir(dir);
}

ExperimentRecording recordExperiment(const ExperimentSetup& setup, Simulator& simulator, std::uint64_t seed,
                                     const std::function<CycleObserver()>& more, std::uint64_t experiment) {
  ExperimentRecording recording;
  CycleObserver observe_more = more ? more() : CycleObserver{};
  double last_time = -std::numeric_limits<double>::infinity();
  const CycleObserver observer = [&](const Simulator& s, const Perception& p, const GroundTruth& g,
                                     const JointVelocities& command) {
    // Time goes back within an experiment only when ExperimentSetup::run starts it over (its
    // server was replaced): what was recorded belongs to the attempt that was given up.
    if (p.time_s < last_time) {
      recording.joint_angle_deg.clear();
      recording.truth.clear();
      if (more) {
        observe_more = {};  // the old observer closes its file before the new one opens it
        observe_more = more();
      }
    }
    last_time = p.time_s;
    recording.joint_angle_deg.push_back(p.joint_angle_deg);
    recording.truth.push_back(g);
    if (observe_more) observe_more(s, p, g, command);
  };
  recording.data = setup.run(simulator, initialPoint(setup.behaviour().parameters()), seed, observer, experiment);
  return recording;
}

ComparisonReport SimulatorComparison::run(const Hooks& hooks) const {
  ComparisonReport report;
  report.config = config_;
  report.seed = job_a_->seed();
  report.a = a_;
  report.b = b_;
  // One instance per side for all its experiments, as `run` does: reset() makes them independent.
  const std::unique_ptr<Simulator> simulator_a = job_a_->setup().makeSimulator(report.seed);
  const std::unique_ptr<Simulator> simulator_b = job_b_->setup().makeSimulator(report.seed);
  for (int k = 0; k < experiments(); ++k) {
    ExperimentComparison e;
    e.index = k;
    e.seed = RunJob::experimentSeed(report.seed, static_cast<std::uint64_t>(k));
    const auto observers = [&](Side side) -> std::function<CycleObserver()> {
      if (!hooks.observe) return {};
      return [&hooks, side, k] { return hooks.observe(side, k); };
    };
    const auto number = static_cast<std::uint64_t>(k);
    const ExperimentRecording a = recordExperiment(job_a_->setup(), *simulator_a, e.seed, observers(Side::A), number);
    const ExperimentRecording b = recordExperiment(job_b_->setup(), *simulator_b, e.seed, observers(Side::B), number);
    e.a = a.data;
    e.b = b.data;
    e.cycles_a = a.truth.size();
    e.cycles_b = b.truth.size();
    e.difference = compareRecordings(a, b);
    report.experiments.push_back(std::move(e));
    if (hooks.compared) hooks.compared(k, a, b);
  }
  return report;
}

}  // namespace skillforge::kernel
