#include "tools/fidelity.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "core/csv.hpp"
#include "report/svg_chart.hpp"
#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

constexpr double kDegPerRad = 180 / 3.14159265358979323846;
constexpr double kBallStillSpeed_m_s = 0.01;

// A capture CSV: a header, then rows of numbers (blank = absent, NaN).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name, const fs::path& file) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(file.string() + ": has no column '" + name + "'");
    return std::size_t(it - header.begin());
  }
};

Table readTable(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the capture (is --captures the simspark-captures folder?)");
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> fields = csvSplit(line);
    if (t.header.empty()) {
      t.header = fields;
      continue;
    }
    std::vector<double> row;
    for (const auto& f : fields) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      row.push_back(f.empty() || *end != '\0' ? NAN : v);
    }
    row.resize(t.header.size(), NAN);
    t.rows.push_back(std::move(row));
  }
  return t;
}

// The recorded robot starts in mid-air, is beamed down and settles by cycle 20; ours starts
// standing. Signals are compared from here (the motion itself starts at cycle 50).
constexpr std::size_t kSettled = 25;

SignalError compare(const std::string& name, const std::vector<double>& recorded, const std::vector<double>& simulated) {
  SignalError e{name};
  double sum = 0, lo = INFINITY, hi = -INFINITY;
  std::size_t n = 0;
  for (std::size_t k = kSettled; k < recorded.size() && k < simulated.size(); ++k) {
    if (!std::isfinite(recorded[k])) continue;
    const double d = simulated[k] - recorded[k];
    sum += d * d;
    e.max_abs = std::max(e.max_abs, std::abs(d));
    lo = std::min(lo, recorded[k]), hi = std::max(hi, recorded[k]);
    ++n;
  }
  e.rms = n ? std::sqrt(sum / double(n)) : 0;
  e.recorded_range = n ? hi - lo : 0;
  return e;
}

void plot(const fs::path& dir, const std::string& file, const std::string& title, const std::string& unit,
          const std::vector<double>& recorded, const std::vector<double>& simulated) {
  if (dir.empty()) return;
  Chart chart;
  chart.title = title;
  chart.x_label = "cycle (20 ms)";
  chart.y_label = unit;
  std::vector<double> x;
  for (std::size_t k = 0; k < recorded.size(); ++k) x.push_back(double(k));
  chart.series.push_back({"SimSpark (recorded)", "#222222", false, x, recorded});
  chart.series.push_back({"Simbody (simulated)", "#d62728", false, x, simulated});
  std::ofstream(dir / file) << renderSvg(chart);
}

// The plotted signals side by side, one row per cycle, for a closer look than the plots give.
void writeColumns(const fs::path& dir, const std::string& file,
                  const std::vector<std::pair<std::string, const std::vector<double>*>>& columns) {
  if (dir.empty() || columns.empty()) return;
  std::ofstream out(dir / file);
  out << "cycle";
  for (const auto& [name, values] : columns) out << ',' << name;
  out << '\n';
  for (std::size_t k = 0; k < columns.front().second->size(); ++k) {
    out << k;
    for (const auto& [name, values] : columns) out << ',' << (k < values->size() ? (*values)[k] : NAN);
    out << '\n';
  }
}

JointVelocities zero() { return JointVelocities{}; }

}  // namespace

FidelityReport measureFidelity(Simulator& sim, const fs::path& captures, const fs::path& plots_dir) {
  FidelityReport r;
  if (!plots_dir.empty()) fs::create_directories(plots_dir);

  // Standing: the recording's settled cycles (the robot touches down in cycle 4, settles by ~20).
  {
    const fs::path file = captures / "agent_stand_ground_truth.csv";
    const Table t = readTable(file);
    const std::size_t force = t.column("frp_fz_total", file), height = t.column("torso_z", file);
    double f = 0, h = 0;
    int n = 0;
    for (std::size_t k = 50; k < t.rows.size(); ++k)
      if (std::isfinite(t.rows[k][force])) f += t.rows[k][force], h += t.rows[k][height], ++n;
    r.stand_force_recorded_n = f / n;
    r.stand_height_recorded_m = h / n;
    sim.reset(1);
    sim.beamAgent(-3, 0, 0);
    double sf = 0, sh = 0;
    int m = 0;
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const Perception& p = sim.step(zero());
      if (k >= 50) sf += p.left_foot.force_n.z + p.right_foot.force_n.z, sh += sim.groundTruth().torso_position_m.z, ++m;
    }
    r.stand_force_simulated_n = sf / m;
    r.stand_height_simulated_m = sh / m;
  }

  // The scripted motion, with the server's latency.
  {
    const fs::path file = captures / "agent_motion_trace.csv";
    const Table t = readTable(file);
    std::vector<std::size_t> command(kJointCount), angle(kJointCount);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      command[j] = t.column("cmd_" + std::string(kJoints[j].effector), file);
      angle[j] = t.column(std::string(kJoints[j].name), file);
    }
    const std::size_t gx = t.column("gyr_x", file), gy = t.column("gyr_y", file), gz = t.column("gyr_z", file),
                      tz = t.column("torso_z", file);
    std::vector<std::vector<double>> rec_angle(kJointCount), sim_angle(kJointCount);
    std::vector<double> rec_g[3], sim_g[3], rec_z, sim_z;
    sim.reset(1);
    sim.beamAgent(-3, 0, 0);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
      const Perception& p = sim.perception();  // our percept k
      for (std::size_t j = 0; j < kJointCount; ++j) {
        rec_angle[j].push_back(t.rows[k][angle[j]]);
        sim_angle[j].push_back(p.joint_angle_deg[j]);
      }
      const double g[3] = {p.gyro_deg_s.x, p.gyro_deg_s.y, p.gyro_deg_s.z};
      const std::size_t gc[3] = {gx, gy, gz};
      for (int a = 0; a < 3; ++a) rec_g[a].push_back(t.rows[k][gc[a]]), sim_g[a].push_back(g[a]);
      rec_z.push_back(t.rows[k][tz]);
      sim_z.push_back(sim.groundTruth().torso_position_m.z);
      // The command that answered percept k, sent as the agent sent it: where it first shows is
      // the simulator's own latency (the server's: percept k + 2).
      JointVelocities c{};
      for (std::size_t j = 0; j < kJointCount; ++j) c[j] = t.rows[k][command[j]];
      sim.step(c);
    }
    std::vector<std::pair<std::string, const std::vector<double>*>> columns;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      bool moved = false;
      for (const auto& row : t.rows) moved = moved || row[command[j]] != 0;
      if (!moved) continue;
      columns.push_back({std::string(kJoints[j].name) + "_recorded_deg", &rec_angle[j]});
      columns.push_back({std::string(kJoints[j].name) + "_simulated_deg", &sim_angle[j]});
      r.joints.push_back(compare(std::string(kJoints[j].name), rec_angle[j], sim_angle[j]));
      plot(plots_dir, "motion_" + std::string(kJoints[j].name) + ".svg",
           std::string(kJoints[j].name) + " (" + std::string(kJoints[j].what) + ") in the scripted motion", "deg",
           rec_angle[j], sim_angle[j]);
    }
    r.gyro_x = compare("gyro_x", rec_g[0], sim_g[0]);
    r.gyro_y = compare("gyro_y", rec_g[1], sim_g[1]);
    r.gyro_z = compare("gyro_z", rec_g[2], sim_g[2]);
    r.torso_height = compare("torso_z", rec_z, sim_z);
    plot(plots_dir, "motion_gyro_x.svg", "gyroscope x in the scripted motion", "deg/s", rec_g[0], sim_g[0]);
    plot(plots_dir, "motion_torso_height.svg", "torso height in the scripted motion", "m", rec_z, sim_z);
    for (int a = 0; a < 3; ++a) {
      const std::string axis = "gyro_" + std::string(1, char('x' + a));
      columns.push_back({axis + "_recorded_deg_s", &rec_g[a]});
      columns.push_back({axis + "_simulated_deg_s", &sim_g[a]});
    }
    columns.push_back({"torso_z_recorded_m", &rec_z});
    columns.push_back({"torso_z_simulated_m", &sim_z});
    writeColumns(plots_dir, "motion.csv", columns);
  }

  // The ball rolled at 3 m/s.
  {
    const fs::path file = captures / "ball_roll.csv";
    const Table t = readTable(file);
    const std::size_t bx = t.column("ball_x", file), ts = t.column("t_s", file);
    r.ball_stop_recorded_m = t.rows.back()[bx];
    for (std::size_t k = 2; k < t.rows.size(); ++k)
      if ((t.rows[k][bx] - t.rows[k - 1][bx]) / 0.02 < kBallStillSpeed_m_s) {
        r.ball_stop_time_recorded_s = t.rows[k][ts];
        break;
      }
    sim.reset(1);
    sim.beamAgent(-5, 0, 0);
    sim.placeBall({0, 0, kBallRadius_m}, {3, 0, 0});
    const double kicked_s = sim.perception().time_s;
    std::vector<double> rec_x, sim_x;
    for (std::size_t k = 1; k < t.rows.size(); ++k) {
      sim.step(zero());
      const GroundTruth g = sim.groundTruth();
      rec_x.push_back(t.rows[k][bx]);
      sim_x.push_back(g.ball_position_m.x);
      if (r.ball_stop_time_simulated_s == 0 && std::hypot(g.ball_velocity_m_s.x, g.ball_velocity_m_s.y) < kBallStillSpeed_m_s)
        r.ball_stop_time_simulated_s = sim.perception().time_s - kicked_s;
    }
    r.ball_stop_simulated_m = sim_x.back();
    plot(plots_dir, "ball_roll.svg", "the ball sent at 3 m/s: x", "m", rec_x, sim_x);
  }
  return r;
}

nlohmann::ordered_json toJson(const FidelityReport& r) {
  auto signal = [](const SignalError& e) {
    return nlohmann::ordered_json{{"name", e.name}, {"rms", e.rms}, {"max_abs", e.max_abs}, {"recorded_range", e.recorded_range}};
  };
  nlohmann::ordered_json joints = nlohmann::ordered_json::array();
  for (const auto& j : r.joints) joints.push_back(signal(j));
  return {{"stand", {{"foot_force_recorded_n", r.stand_force_recorded_n}, {"foot_force_simulated_n", r.stand_force_simulated_n},
                     {"torso_height_recorded_m", r.stand_height_recorded_m}, {"torso_height_simulated_m", r.stand_height_simulated_m}}},
          {"motion", {{"joint_angle_deg", joints}, {"gyro_deg_s", {signal(r.gyro_x), signal(r.gyro_y), signal(r.gyro_z)}},
                      {"torso_height_m", signal(r.torso_height)}}},
          {"ball", {{"stop_distance_recorded_m", r.ball_stop_recorded_m}, {"stop_distance_simulated_m", r.ball_stop_simulated_m},
                    {"stop_time_recorded_s", r.ball_stop_time_recorded_s}, {"stop_time_simulated_s", r.ball_stop_time_simulated_s}}}};
}

}  // namespace skillforge::kernel
