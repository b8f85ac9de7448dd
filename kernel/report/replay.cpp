#include "report/replay.hpp"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "skillforge-replay";
constexpr int kVersion = 1;
constexpr double kMm = 1000.0, kQuaternionScale = 10000.0;

long long fixed(double v, double scale) { return std::llround(v * scale); }

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }
Vec3 vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

json frameToJson(const ReplayFrame& f) {
  json row = json::array({fixed(f.time_s, 1000), fixed(f.ball_m.x, kMm), fixed(f.ball_m.y, kMm), fixed(f.ball_m.z, kMm)});
  for (const Pose& p : f.bodies)
    for (const long long v : {fixed(p.position_m.x, kMm), fixed(p.position_m.y, kMm), fixed(p.position_m.z, kMm),
                              fixed(p.qw, kQuaternionScale), fixed(p.qx, kQuaternionScale),
                              fixed(p.qy, kQuaternionScale), fixed(p.qz, kQuaternionScale)})
      row.push_back(v);
  return row;
}

}  // namespace

std::string replayJson(const Replay& replay) {
  json out = {{"format", kFormat},
              {"version", kVersion},
              {"title", replay.title},
              {"kind", replay.kind},
              {"cycle_s", replay.cycle_s},
              {"field", {{"half_length_m", kFieldHalfLength_m}, {"half_width_m", kFieldHalfWidth_m}}},
              {"ball_radius_m", kBallRadius_m},
              {"encoding",
               "frame = [time ms, ball x y z mm, then per body: x y z mm, qw qx qy qz x 10000], bodies in order"}};
  json bodies = json::array();
  for (const BodyModel& b : replay.bodies) {
    json shapes = json::array();
    for (const BodyShape& s : b.shapes)
      shapes.push_back({{"kind", s.kind == BodyShape::Kind::Box ? "box" : "sphere"},
                        {"size_m", s.kind == BodyShape::Kind::Box ? vec(s.size_m) : json(s.size_m.x)},
                        {"centre_m", vec(s.centre_m)}});
    bodies.push_back({{"name", b.name}, {"shapes", shapes}});
  }
  out["bodies"] = bodies;
  json segments = json::array();
  for (const ReplaySegment& s : replay.segments) segments.push_back({{"first_frame", s.first_frame}, {"label", s.label}});
  out["segments"] = segments;
  if (replay.has_plan) {
    json obstacles = json::array();
    for (const ReplayObstacle& o : replay.plan.obstacles)
      obstacles.push_back({{"x_m", o.x_m}, {"y_m", o.y_m}, {"radius_m", o.radius_m}, {"influence_m", o.influence_m}});
    out["plan"] = {{"obstacles", obstacles}, {"path", replay.plan.path}, {"goal", replay.plan.goal}};
  }
  json frames = json::array();
  for (const ReplayFrame& f : replay.frames) frames.push_back(frameToJson(f));
  out["frames"] = frames;
  return out.dump();
}

void writeReplay(const Replay& replay, const std::filesystem::path& file) {
  std::ofstream stream(file);
  if (!stream) throw InputError(file.string() + ": cannot write the replay (does the folder exist?)");
  stream << replayJson(replay) << '\n';
  if (!stream) throw InputError(file.string() + ": writing the replay failed (disk full?)");
}

Replay readReplay(const std::filesystem::path& file) {
  std::ifstream stream(file);
  if (!stream) throw InputError(file.string() + ": cannot read the replay (no such file?)");
  json in;
  try {
    in = json::parse(stream);
  } catch (const json::parse_error& e) {
    throw InputError(file.string() + ": not a replay: " + e.what() + " (make one with skillforge run --record)");
  }
  const auto bad = [&](const std::string& what) {
    return InputError(file.string() + ": not a valid replay: " + what + " (make one with skillforge run --record)");
  };
  if (!in.is_object() || in.value("format", "") != kFormat) throw bad("no \"format\": \"skillforge-replay\"");
  if (in.value("version", 0) != kVersion)
    throw bad("version " + std::to_string(in.value("version", 0)) + ", this skillforge reads version " +
              std::to_string(kVersion));
  try {
    Replay r;
    r.title = in.value("title", "");
    r.kind = in.value("kind", "experiment");
    r.cycle_s = in.value("cycle_s", kAgentCycle_s);
    for (const json& b : in.at("bodies")) {
      BodyModel model{b.at("name").get<std::string>(), {}};
      for (const json& s : b.at("shapes")) {
        const bool box = s.at("kind").get<std::string>() == "box";
        model.shapes.push_back({box ? BodyShape::Kind::Box : BodyShape::Kind::Sphere,
                                box ? vec(s.at("size_m")) : Vec3{s.at("size_m").get<double>(), 0, 0},
                                vec(s.at("centre_m"))});
      }
      r.bodies.push_back(std::move(model));
    }
    for (const json& s : in.at("segments")) r.segments.push_back({s.at("first_frame").get<std::size_t>(), s.at("label")});
    if (in.contains("plan")) {
      r.has_plan = true;
      for (const json& o : in["plan"].at("obstacles"))
        r.plan.obstacles.push_back({o.at("x_m").get<double>(), o.at("y_m").get<double>(), o.at("radius_m").get<double>(),
                                    o.value("influence_m", 0.0)});
      r.plan.path = in["plan"].at("path").get<std::vector<std::array<double, 3>>>();
      r.plan.goal = in["plan"].at("goal").get<std::array<double, 3>>();
    }
    const std::size_t n = r.bodies.size();
    std::size_t index = 0;
    for (const json& row : in.at("frames")) {
      if (row.size() != 4 && row.size() != 4 + 7 * n)
        throw bad("frame " + std::to_string(index) + " has " + std::to_string(row.size()) + " numbers, not " +
                  std::to_string(4 + 7 * n));
      ReplayFrame f{row[0].get<double>() / 1000, {row[1].get<double>() / kMm, row[2].get<double>() / kMm, row[3].get<double>() / kMm}, {}};
      for (std::size_t b = 0; 4 + 7 * b < row.size(); ++b) {
        const std::size_t k = 4 + 7 * b;
        f.bodies.push_back({{row[k].get<double>() / kMm, row[k + 1].get<double>() / kMm, row[k + 2].get<double>() / kMm},
                            row[k + 3].get<double>() / kQuaternionScale, row[k + 4].get<double>() / kQuaternionScale,
                            row[k + 5].get<double>() / kQuaternionScale, row[k + 6].get<double>() / kQuaternionScale});
      }
      r.frames.push_back(std::move(f));
      ++index;
    }
    return r;
  } catch (const json::exception& e) {
    throw bad(e.what());
  }
}

}  // namespace skillforge::kernel
