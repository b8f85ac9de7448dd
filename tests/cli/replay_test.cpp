// Replays: `run --record` and `plan --record` write them, `view` turns them into a page and a
// strip of stills, an optimization replays its initial and best behaviour in report.html, and
// what is not a replay is refused in one line. The page itself is tested in a browser
// (tests/viewer/viewer_page_test.mjs).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "core/csv.hpp"
#include "report/replay.hpp"
#include "run_command.hpp"

namespace skillforge::test {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(Replay, RunRecordHoldsEveryBodyEveryCycleAndTheMeasuredKick) {
  const auto dir = testDir();
  const std::string replay = (dir / "side.replay.json").string();
  const auto r = runSkillforge("run " + std::string(kSourceDir) + "/configs/kicks/side_kick_left.cfg --json --record " + replay);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto measured = nlohmann::json::parse(r.out).at(0);
  const kernel::Replay rec = kernel::readReplay(replay);
  ASSERT_EQ(rec.bodies.size(), 23u);  // SimSpark's NAO
  EXPECT_EQ(rec.bodies[0].name, "torso");
  ASSERT_EQ(rec.segments.size(), 1u);
  const double simulated = measured["simulation_time_s"].get<double>();
  EXPECT_NEAR(static_cast<double>(rec.frames.size()), simulated / 0.02, 2.0);  // one frame per cycle
  for (const auto& f : rec.frames) ASSERT_EQ(f.bodies.size(), 23u);
  // The ball's path in the replay ends where the experiment measured it (to the millimetre).
  const Vec3 end = rec.frames.back().ball_m;
  EXPECT_NEAR(end.x, measured["ball_final_position_m"]["x"].get<double>(), 0.001);
  EXPECT_NEAR(end.y, measured["ball_final_position_m"]["y"].get<double>(), 0.001);
  // The robot stands on the field: its feet near the ground, its torso at standing height.
  EXPECT_NEAR(rec.frames.front().bodies[0].position_m.z, 0.385, 0.03);
}

TEST(Replay, ViewWritesAPageThatNeedsNothingElseAndAStripOfStills) {
  const auto dir = testDir();
  const std::string replay = (dir / "kick.replay.json").string();
  ASSERT_EQ(runSkillforge("run " + std::string(kSourceDir) + "/configs/kicks/side_kick_left.cfg --record " + replay).exit_code, 0);
  const auto r = runSkillforge("view " + replay + " --strip " + (dir / "strip.svg").string() + " --frames 4 --from front");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = readFile(dir / "kick.replay.html");  // beside the replay by default
  EXPECT_EQ(count(page, "<section class=\"replay\">"), 1u);
  EXPECT_EQ(count(page, "<script src="), 0u);  // everything inline: it opens offline
  EXPECT_EQ(count(page, "<link"), 0u);
  EXPECT_NE(page.find("WebGLRenderer"), std::string::npos);  // three.js is in the page
  const std::string strip = readFile(dir / "strip.svg");
  EXPECT_EQ(count(strip, "t = "), 4u);
  EXPECT_GT(count(strip, "<polygon"), 4u * 20u);  // box faces of the robot in every still
}

TEST(Replay, ViewRefusesWhatIsNotAReplayInOneLine) {
  const auto dir = testDir();
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string broken = write("broken.json", "{\"format\": \"skillforge-replay\", ");
  expectOneLineError(runSkillforge("view " + broken), 2, {broken + ": not a replay", "skillforge run --record"});
  const std::string other = write("other.json", "{\"frames\": []}");
  expectOneLineError(runSkillforge("view " + other), 2, {other + ": not a valid replay", "\"format\""});
  const std::string short_frame = write("short.json",
      "{\"format\":\"skillforge-replay\",\"version\":1,\"bodies\":[{\"name\":\"a\",\"shapes\":[]}],"
      "\"segments\":[],\"frames\":[[0,1,2,3,4]]}");
  expectOneLineError(runSkillforge("view " + short_frame), 2, {short_frame, "frame 0 has 5 numbers, not 11"});
  expectOneLineError(runSkillforge("view " + (dir / "missing.json").string()), 2, {"missing.json: cannot read"});
}

TEST(Replay, AnOptimizationReplaysItsInitialAndBestBehaviourExactlyAsLogged) {
  const auto dir = testDir();
  const std::string src = kSourceDir;
  const auto config = writeConfig(dir, "side.cfg",
      "name = \"side\";\nseed = 3;\nbehavior = \"" + src + "/behaviors/side_kick_left.xml\";\n"
      "slots = [\"legOut\", \"strike\"];\nobjective = \"sideKick\";\nalgorithm = \"hcr\";\nnumExp = 2;\n"
      "nMax = 6;\nuseGyroStabilization = true;\nwaitAfter = 3.0;\nbeamBall = [0.03, 0.16];\n"
      "simulator = { name = \"simbody\"; beamNoise = 0.003; jointNoise = 0.1; };\n"
      "experiment = { prepare = \"" + src + "/behaviors/stand.xml\"; };\n");
  const auto r = runSkillforge("optimize " + config + " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const fs::path run = dir / "run";
  const std::string report = readFile(run / "report.html");
  EXPECT_EQ(count(report, "<section class=\"replay\">"), 2u);
  EXPECT_NE(report.find("<svg"), std::string::npos);  // the fitness curve
  EXPECT_NE(report.find("best fitness"), std::string::npos);
  // Each replay is its evaluation's first experiment run again: the ball ends where the log says.
  const auto summary = nlohmann::json::parse(readFile(run / "summary.json"));
  const auto best_evaluation = summary["best"]["evaluation"].get<std::uint64_t>();
  std::ifstream log(run / "log.csv");
  std::string line;
  std::getline(log, line);
  const std::vector<std::string> header = kernel::csvSplit(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::map<std::uint64_t, std::vector<std::string>> rows;
  while (std::getline(log, line)) {
    auto fields = kernel::csvSplit(line);
    rows[std::stoull(fields.at(column("evaluation")))] = std::move(fields);
  }
  for (const auto& [file, evaluation] : {std::pair{"initial.replay.json", std::uint64_t{0}},
                                         std::pair{"best.replay.json", best_evaluation}}) {
    const kernel::Replay rec = kernel::readReplay(run / file);
    ASSERT_FALSE(rec.frames.empty()) << file;
    const Vec3 start = rec.frames.front().ball_m, end = rec.frames.back().ball_m;
    const double logged_x = std::stod(rows.at(evaluation).at(column("exp0.ball_displacement_x_m")));
    const double logged_y = std::stod(rows.at(evaluation).at(column("exp0.ball_displacement_y_m")));
    EXPECT_NEAR(end.x - start.x, logged_x, 0.002) << file;
    EXPECT_NEAR(end.y - start.y, logged_y, 0.002) << file;
  }
}

TEST(Replay, PlanRecordShowsTheObstaclesThePathAndTheAgentMovingAlongIt) {
  const auto dir = testDir();
  const std::string replay = (dir / "plan.replay.json").string();
  const auto r = runSkillforge("plan " + std::string(kSourceDir) + "/configs/plan_exp2.cfg --json --out " +
                               (dir / "plan").string() + " --record " + replay);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  const kernel::Replay rec = kernel::readReplay(replay);
  ASSERT_TRUE(rec.has_plan);
  EXPECT_EQ(rec.kind, "plan");
  EXPECT_EQ(rec.plan.obstacles.size(), 2u);
  EXPECT_EQ(rec.plan.path.size(), plan["actions"].size() + 1);
  EXPECT_NEAR(rec.frames.back().time_s, plan["predicted_duration_s"].get<double>(), 0.05 * plan["actions"].size());
  const Pose& last = rec.frames.back().bodies.at(0);
  EXPECT_NEAR(last.position_m.x, plan["final_pose"]["x"].get<double>(), 0.01);
  EXPECT_NEAR(last.position_m.y, plan["final_pose"]["y"].get<double>(), 0.01);
  EXPECT_EQ(runSkillforge("view " + replay).exit_code, 0);
}

}  // namespace
}  // namespace skillforge::test
