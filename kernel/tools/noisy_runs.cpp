#include "tools/noisy_runs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include "core/config_file.hpp"
#include "optimization/run_job.hpp"
#include "report/svg_chart.hpp"
#include "skillforge/error.hpp"
#include "tools/every_core.hpp"
#include "tools/miss_wording.hpp"
#include "tools/server_recording.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

double noiseSetting(const Value& simulator, const char* key, const fs::path& file) {
  const Value* v = simulator.find(key);
  if (!v || !v->isNumber())
    throw InputError(file.string() + ": simulator." + key + " is missing: the noisy runs need the beam noise they were recorded with");
  return v->asFloat();
}

nlohmann::ordered_json toJson(const Spread& s) {
  return {{"runs", s.runs},
          {"falls", s.falls},
          {"mean_ball_distance_m", s.mean_ball_distance_m},
          {"sd_ball_distance_m", s.sd_ball_distance_m},
          {"mean_displacement_m", {{"x", s.mean_displacement_m.x}, {"y", s.mean_displacement_m.y}}},
          {"sd_displacement_m", s.sd_displacement_m},
          {"mean_turn_deg", s.mean_turn_deg},
          {"sd_turn_deg", s.sd_turn_deg}};
}

// Spreads agree within a factor of 2, or an absolute slack for spreads near nothing.
bool spreadsAgree(double server, double simulated, double slack) {
  return std::abs(simulated - server) <= slack || (simulated <= 2 * server && server <= 2 * simulated);
}

}  // namespace

NoisyRunsSet readNoisyRuns(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such folder of noisy server runs");
  NoisyRunsSet set;
  const fs::path simulator_file = dir / "server_simulator.cfg";
  if (!fs::exists(simulator_file))
    throw InputError(simulator_file.string() + ": the noisy runs need the simulator file they were recorded with (record.sh copies it)");
  const Settings config = readConfigFile(simulator_file);
  const Value* simulator = config.find("simulator");
  if (!simulator || !simulator->is(Value::Type::Group))
    throw InputError(simulator_file.string() + ": no simulator = { ... } group in it");
  set.beam_noise_m = noiseSetting(*simulator, "beamNoise", simulator_file);
  set.beam_angle_noise_deg = noiseSetting(*simulator, "beamAngleNoise", simulator_file);
  for (const auto& folder : fs::directory_iterator(dir)) {
    if (!folder.is_directory()) continue;
    NoisyRuns walk;
    walk.name = folder.path().filename().string();
    walk.config = folder.path() / "run.cfg";
    if (!fs::exists(walk.config)) throw InputError(walk.config.string() + ": noisy server runs need their run.cfg");
    walk.server = readOutcomes(folder.path() / "outcomes.json", "cannot read the server's runs (record.sh writes them)");
    set.walks.push_back(std::move(walk));
  }
  std::sort(set.walks.begin(), set.walks.end(), [](const NoisyRuns& a, const NoisyRuns& b) { return a.name < b.name; });
  return set;
}

Spread spreadOf(const std::vector<ExperimentOutcome>& runs) {
  Spread s;
  s.runs = static_cast<int>(runs.size());
  const auto variance = [](double sum, double squares, int n) {
    return n > 1 ? std::max(0.0, (squares - sum * sum / n) / (n - 1)) : 0.0;
  };
  double sb = 0, sbb = 0;
  for (const ExperimentOutcome& e : runs) {
    const double b = ballDistance(e);
    sb += b, sbb += b * b;
  }
  if (s.runs > 0) s.mean_ball_distance_m = sb / s.runs, s.sd_ball_distance_m = std::sqrt(variance(sb, sbb, s.runs));
  double sx = 0, sy = 0, st = 0, sxx = 0, syy = 0, stt = 0;
  for (const ExperimentOutcome& e : runs) {
    if (e.fell) {
      ++s.falls;
      continue;  // a fallen robot's displacement and turn are its roll on the ground
    }
    const double x = e.agent_displacement_m.x, y = e.agent_displacement_m.y, t = e.agent_turn_deg;
    sx += x, sy += y, st += t, sxx += x * x, syy += y * y, stt += t * t;
  }
  const int n = s.runs - s.falls;
  if (n == 0) return s;
  s.mean_displacement_m = {sx / n, sy / n, 0};
  s.mean_turn_deg = st / n;
  s.sd_displacement_m = std::sqrt(variance(sx, sxx, n) + variance(sy, syy, n));
  s.sd_turn_deg = std::sqrt(variance(st, stt, n));
  return s;
}

namespace {

// The standard error of the difference of two means, from each side's sd and count.
double differenceError(double sd_a, int n_a, double sd_b, int n_b) {
  return std::sqrt(sd_a * sd_a / std::max(n_a, 1) + sd_b * sd_b / std::max(n_b, 1));
}

void fallMisses(const Spread& server, const Spread& simulated, std::vector<std::string>& misses) {
  const double p_server = static_cast<double>(server.falls) / std::max(server.runs, 1);
  const double p_simulated = static_cast<double>(simulated.falls) / std::max(simulated.runs, 1);
  const double p = static_cast<double>(server.falls + simulated.falls) / std::max(server.runs + simulated.runs, 1);
  const double se = std::sqrt(p * (1 - p) * (1.0 / std::max(server.runs, 1) + 1.0 / std::max(simulated.runs, 1)));
  if (std::abs(p_simulated - p_server) > 2 * se + 1.0 / std::max(server.runs, 1))
    misses.push_back("falls in " + std::to_string(simulated.falls) + " of " + std::to_string(simulated.runs) +
                     " runs against the server's " + std::to_string(server.falls) + " of " + std::to_string(server.runs));
}

void ballMisses(const Spread& server, const Spread& simulated, std::vector<std::string>& misses) {
  if (std::max(server.mean_ball_distance_m, simulated.mean_ball_distance_m) < 0.10) return;  // no kick
  const double se = differenceError(server.sd_ball_distance_m, server.runs, simulated.sd_ball_distance_m, simulated.runs);
  if (std::abs(simulated.mean_ball_distance_m - server.mean_ball_distance_m) >
      std::max({0.10 * server.mean_ball_distance_m, 0.15, 2 * se}))
    misses.push_back("mean ball distance " + fixedNumber(simulated.mean_ball_distance_m, 3) + " m against " +
                     fixedNumber(server.mean_ball_distance_m, 3) + " m");
  if (!spreadsAgree(server.sd_ball_distance_m, simulated.sd_ball_distance_m, 0.15))
    misses.push_back("ball distance spread " + fixedNumber(simulated.sd_ball_distance_m, 3) + " m against " +
                     fixedNumber(server.sd_ball_distance_m, 3) + " m");
}

void endingMisses(const Spread& server, const Spread& simulated, std::vector<std::string>& misses) {
  const int n_server = server.runs - server.falls, n_simulated = simulated.runs - simulated.falls;
  if (n_server < 3 || n_simulated < 3) return;
  const double d = std::hypot(simulated.mean_displacement_m.x - server.mean_displacement_m.x,
                              simulated.mean_displacement_m.y - server.mean_displacement_m.y);
  const double length = std::hypot(server.mean_displacement_m.x, server.mean_displacement_m.y);
  const double d_se = differenceError(server.sd_displacement_m, n_server, simulated.sd_displacement_m, n_simulated);
  if (d > std::max({0.10 * length, 0.10, 2 * d_se}))
    misses.push_back("mean displacement off by " + fixedNumber(d, 3) + " m (of " + fixedNumber(length, 3) + " m)");
  if (!spreadsAgree(server.sd_displacement_m, simulated.sd_displacement_m, 0.03))
    misses.push_back("displacement spread " + fixedNumber(simulated.sd_displacement_m, 3) + " m against " +
                     fixedNumber(server.sd_displacement_m, 3) + " m");
  const double turn = simulated.mean_turn_deg - server.mean_turn_deg;
  if (std::abs(turn) > std::max(15.0, 2 * differenceError(server.sd_turn_deg, n_server, simulated.sd_turn_deg, n_simulated)))
    misses.push_back("mean turn off by " + fixedNumber(turn, 1) + " deg");
  if (!spreadsAgree(server.sd_turn_deg, simulated.sd_turn_deg, 3.0))
    misses.push_back("turn spread " + fixedNumber(simulated.sd_turn_deg, 1) + " deg against " + fixedNumber(server.sd_turn_deg, 1) + " deg");
}

}  // namespace

std::vector<std::string> spreadMisses(const Spread& server, const Spread& simulated) {
  std::vector<std::string> misses;
  fallMisses(server, simulated, misses);
  ballMisses(server, simulated, misses);
  endingMisses(server, simulated, misses);
  return misses;
}

std::vector<NoisyRunsFidelity> measureNoisyRuns(const NoisyRunsSet& set, PluginRegistry& registry,
                                                const std::optional<Value>& simulator) {
  Value group = simulator.value_or(Value::group());
  group.set("beamNoise", set.beam_noise_m);
  group.set("beamAngleNoise", set.beam_angle_noise_deg);
  // Every config is read here, so a broken one stops the measurement before anything runs; the
  // walks then run on every core, each on a simulator of its own (as an optimization's threads
  // do), each walk's runs seeded as one serial run would seed them.
  std::vector<std::unique_ptr<RunJob>> jobs;
  for (const NoisyRuns& walk : set.walks)
    jobs.push_back(std::make_unique<RunJob>(walk.config, registry, std::nullopt,
                                            ExperimentOverrides{group, {}, static_cast<int>(walk.server.size())}));
  std::vector<std::vector<ExperimentOutcome>> simulated(jobs.size());
  onEveryCore(jobs.size(), [&](std::size_t i) { simulated[i] = jobs[i]->run(); });

  std::vector<NoisyRunsFidelity> out;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const NoisyRuns& walk = set.walks[i];
    NoisyRunsFidelity r;
    r.name = walk.name;
    r.server_runs = walk.server;
    r.simulated_runs = simulated[i];
    r.server = spreadOf(walk.server);
    r.simulated = spreadOf(simulated[i]);
    r.misses = spreadMisses(r.server, r.simulated);
    // A run the simulator could not finish is a miss of its own; the other walks still count.
    for (std::size_t k = 0; k < simulated[i].size(); ++k)
      if (!simulated[i][k].failure.empty()) {
        r.misses.insert(r.misses.begin(), "run " + std::to_string(k) + " failed: " + simulated[i][k].failure);
        break;
      }
    out.push_back(std::move(r));
  }
  return out;
}

nlohmann::ordered_json toJson(const std::vector<NoisyRunsFidelity>& results) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const NoisyRunsFidelity& r : results)
    all.push_back({{"name", r.name},
                   {"holds", r.misses.empty()},
                   {"misses", r.misses},
                   {"server", toJson(r.server)},
                   {"simulated", toJson(r.simulated)}});
  return all;
}

void writeEndingsPlot(const NoisyRunsFidelity& walk, const std::string& simulated_label, const std::filesystem::path& file) {
  // A kick is where its ball went; a walk where the agent did.
  const bool kick = std::max(walk.server.mean_ball_distance_m, walk.simulated.mean_ball_distance_m) >= 0.10;
  Chart chart;
  chart.title = walk.name + ": where " + (kick ? "the ball" : "the agent") + " ended (" +
                std::to_string(walk.server_runs.size()) + " runs, each beamed a little off)";
  chart.x_label = kick ? "ball displacement x (m)" : "displacement x (m)";
  chart.y_label = kick ? "ball displacement y (m)" : "displacement y (m)";
  const auto add = [&](const std::vector<ExperimentOutcome>& runs, bool fell, const std::string& label, const char* colour) {
    ChartSeries s{label, colour, true, {}, {}};
    for (const ExperimentOutcome& e : runs) {
      const Vec3& d = kick ? e.ball_displacement_m : e.agent_displacement_m;
      if (e.fell == fell) s.x.push_back(d.x), s.y.push_back(d.y);
    }
    if (!s.x.empty()) chart.series.push_back(std::move(s));
  };
  add(walk.server_runs, false, "server: stood", "#1f77b4");
  add(walk.simulated_runs, false, simulated_label + ": stood", "#ff7f0e");
  add(walk.server_runs, true, "server: fell", "#9467bd");
  add(walk.simulated_runs, true, simulated_label + ": fell", "#d62728");
  std::ofstream out(file);
  out << renderSvg(chart, 820, 520);
  if (!out) throw InputError(file.string() + ": cannot write the plot");
}

}  // namespace skillforge::kernel
