#include "tools/server_recording.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "core/csv.hpp"
#include "experiment/experiment_json.hpp"
#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;

ExperimentRecording readTrace(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string() + ": cannot read the recording's trace");
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> header = csvSplit(line);
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  const auto at = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end()) throw InputError(csv.string() + ":1: no column '" + name + "' (not a `skillforge run --trace` file?)");
    return it->second;
  };
  std::array<std::size_t, kJointCount> joints{};
  for (std::size_t j = 0; j < kJointCount; ++j) joints[j] = at(std::string(kJoints[j].name) + "_deg");
  const std::size_t tx = at("torso_x_m"), ty = at("torso_y_m"), tz = at("torso_z_m"), heading = at("torso_heading_deg"),
                    up = at("torso_up_z"), fallen = at("fallen"), bx = at("ball_x_m"), by = at("ball_y_m"), bz = at("ball_z_m"),
                    lx = at("left_foot_x_m"), ly = at("left_foot_y_m"), lz = at("left_foot_z_m"),
                    rx = at("right_foot_x_m"), ry = at("right_foot_y_m"), rz = at("right_foot_z_m");
  ExperimentRecording r;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> f = csvSplit(line);
    if (f.size() != header.size())
      throw InputError(csv.string() + ":" + std::to_string(number) + ": " + std::to_string(f.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    const auto v = [&](std::size_t c) {
      try {
        return std::stod(f[c]);
      } catch (const std::exception&) {
        throw InputError(csv.string() + ":" + std::to_string(number) + ": '" + f[c] + "' in column " + header[c] +
                         " is not a number");
      }
    };
    JointAngles angles{};
    for (std::size_t j = 0; j < kJointCount; ++j) angles[j] = v(joints[j]);
    GroundTruth g;
    g.torso_position_m = {v(tx), v(ty), v(tz)};
    g.torso_heading_deg = v(heading);
    g.torso_up.z = v(up);
    g.fallen = v(fallen) != 0;
    g.ball_position_m = {v(bx), v(by), v(bz)};
    g.left_foot_m = {v(lx), v(ly), v(lz)};
    g.right_foot_m = {v(rx), v(ry), v(rz)};
    r.joint_angle_deg.push_back(angles);
    r.truth.push_back(g);
  }
  return r;
}

std::vector<ExperimentOutcome> readOutcomes(const fs::path& json, const std::string& unreadable) {
  std::ifstream in(json);
  if (!in) throw InputError(json.string() + ": " + unreadable);
  nlohmann::json all;
  try {
    all = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(json.string() + ": not JSON: " + e.what());
  }
  if (!all.is_array() || all.empty()) throw InputError(json.string() + ": no experiment in it");
  std::vector<ExperimentOutcome> out;
  for (const nlohmann::json& e : all) out.push_back(experimentFromJson(e, json.string()));
  return out;
}

std::vector<ServerRecording> readServerRecordings(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such folder of server recordings");
  std::vector<ServerRecording> out;
  for (const auto& set : fs::directory_iterator(dir)) {
    if (!set.is_directory()) continue;
    for (const auto& folder : fs::directory_iterator(set.path())) {
      if (!folder.is_directory()) continue;
      ServerRecording r;
      r.name = folder.path().filename().string();
      r.set = set.path().filename().string();
      r.config = folder.path() / "run.cfg";
      if (!fs::exists(r.config)) throw InputError(r.config.string() + ": a server recording needs its run.cfg");
      r.server = readTrace(folder.path() / "server.csv");
      r.server.data =
          readOutcomes(folder.path() / "outcome.json", "cannot read the recording's outcome (record.sh writes it)").at(0);
      out.push_back(std::move(r));
    }
  }
  std::sort(out.begin(), out.end(), [](const ServerRecording& a, const ServerRecording& b) {
    return a.set != b.set ? a.set < b.set : a.name < b.name;
  });
  return out;
}

}  // namespace skillforge::kernel
