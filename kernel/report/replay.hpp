// A replay: what `skillforge view` plays and `--record` writes. One JSON file (docs/viewer.md):
// the bodies' shapes once, then per cycle the time, the ball and every body's pose as integers
// (millimetres, quaternions x 10,000), so ten seconds of a NAO are about 300 kB. A plan adds its
// obstacles and path; experiments recorded one after another are segments of one replay.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "skillforge/world.hpp"

namespace skillforge::kernel {

struct ReplayFrame {
  double time_s = 0;
  Vec3 ball_m;
  std::vector<Pose> bodies;  // in the order of Replay::bodies
};

struct ReplaySegment {
  std::size_t first_frame = 0;
  std::string label;  // "experiment 2", "initial", "best"
};

struct ReplayObstacle {
  double x_m = 0, y_m = 0, radius_m = 0;
  double influence_m = 0;  // where the planner's penalty reaches (drawn on the ground); 0: none
};

struct ReplayPlan {
  std::vector<ReplayObstacle> obstacles;
  std::vector<std::array<double, 3>> path;  // (x, y, heading_deg) after each action
  std::array<double, 3> goal{};
};

struct Replay {
  std::string title;
  std::string kind = "experiment";  // or "plan"
  double cycle_s = kAgentCycle_s;
  std::vector<BodyModel> bodies;
  std::vector<ReplayFrame> frames;
  std::vector<ReplaySegment> segments;
  bool has_plan = false;
  ReplayPlan plan;
};

// The replay as its file holds it (one line of JSON).
std::string replayJson(const Replay& replay);
// Throws InputError naming the file when it cannot be written.
void writeReplay(const Replay& replay, const std::filesystem::path& file);
// Throws InputError naming the file (and what is wrong) for a file that is not a replay.
Replay readReplay(const std::filesystem::path& file);

}  // namespace skillforge::kernel
