// SimSpark's protocol on the official server's own messages (tests/data/simspark-captures, from
// rcssserver3d 0.7.3): every recorded message parses, the values are the ones the capture's
// trace holds, the messages SkillForge writes are byte for byte the recorded client's, frames
// survive any split of the byte stream, and broken input is an error saying what broke.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <gtest/gtest.h>

#include "agent_messages.hpp"
#include "capture_transcript.hpp"
#include "core/csv.hpp"
#include "framing.hpp"
#include "monitor_commands.hpp"
#include "monitor_state.hpp"
#include "sexp.hpp"
#include "test_paths.hpp"

namespace skillforge::test {
namespace {

using namespace skillforge::simspark;

const std::string kCaptures = std::string(kSourceDir) + "/tests/data/simspark-captures/";

using Line = TranscriptLine;

std::vector<Line> transcript(const std::string& file) {
  std::vector<Line> out = readTranscript(kCaptures + file);
  EXPECT_FALSE(out.empty()) << file;
  return out;
}

std::vector<std::map<std::string, std::string>> csvRows(const std::string& file) {
  std::ifstream in(kCaptures + file);
  std::string line;
  std::getline(in, line);
  const auto header = kernel::csvSplit(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto fields = kernel::csvSplit(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST(SimSparkProtocol, EveryRecordedPerceptParses) {
  for (const char* file : {"agent_handshake.txt", "agent_motion_300cycles.txt"}) {
    std::size_t percepts = 0;
    for (const Line& l : transcript(file)) {
      if (l.from != 'S') continue;
      const Percept p = parsePercept(l.payload);
      ++percepts;
      EXPECT_GT(p.server_time_s, 0) << file;
      for (bool seen : p.has_joint) EXPECT_TRUE(seen) << file << ": a joint without its HJ";
      EXPECT_TRUE(p.has_gyro && p.has_accel) << file;
      EXPECT_FALSE(p.play_mode.empty()) << file;
    }
    EXPECT_GE(percepts, 10u) << file;
  }
}

TEST(SimSparkProtocol, PerceptsHoldTheValuesOfTheCapturesTrace) {
  const auto lines = transcript("agent_motion_300cycles.txt");
  std::vector<Percept> percepts;
  for (const Line& l : lines)
    if (l.from == 'S') percepts.push_back(parsePercept(l.payload));
  const auto rows = csvRows("agent_motion_trace.csv");
  ASSERT_EQ(rows.size(), 300u);
  ASSERT_EQ(percepts.size(), 302u);  // P0 after (scene), P1 after (init), then cycles 0..299
  const auto number = [](const std::string& s) { return s.empty() ? 0.0 : std::stod(s); };
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Percept& p = percepts[k + 2];
    const auto& row = rows[k];
    EXPECT_DOUBLE_EQ(p.server_time_s, number(row.at("server_time")));
    EXPECT_EQ(p.play_mode, row.at("playmode"));
    for (std::size_t j = 0; j < kJointCount; ++j)
      ASSERT_NEAR(p.perception.joint_angle_deg[j], number(row.at(std::string(kJoints[j].name))), 1e-9) << "cycle " << k;
    EXPECT_NEAR(p.perception.gyro_deg_s.y, number(row.at("gyr_y")), 1e-9);
    EXPECT_NEAR(p.perception.accel_m_s2.z, number(row.at("acc_z")), 1e-9);
    // A foot in contact has an FRP; the trace leaves a foot out of contact blank.
    EXPECT_EQ(p.perception.left_foot.in_contact, !row.at("lf_fz").empty()) << "cycle " << k;
    EXPECT_NEAR(p.perception.left_foot.force_n.z, number(row.at("lf_fz")), 1e-9);
    EXPECT_NEAR(p.perception.right_foot.point_m.y, number(row.at("rf_cy")), 1e-9);
  }
}

TEST(SimSparkProtocol, WritesWhatTheRecordedClientWrote) {
  const auto lines = transcript("agent_motion_300cycles.txt");
  EXPECT_EQ(lines[0].payload, sceneMessage());
  EXPECT_EQ(lines[2].payload, initMessage(1, "SkillForge") + std::string(kSyncMessage));
  JointVelocities zero{};
  ASSERT_EQ(lines[4].from, 'C');
  EXPECT_EQ(lines[4].payload, beamMessage(-3, 0, 0) + effectorMessage(zero) + std::string(kSyncMessage));
  // Every cycle's reply: the trace's commanded velocities, as the client sent them.
  const auto rows = csvRows("agent_motion_trace.csv");
  std::size_t cycle = 0, checked = 0;
  for (std::size_t i = 5; i + 1 < lines.size() && cycle < rows.size(); ++i) {
    if (lines[i].from != 'S' || lines[i + 1].from != 'C') continue;
    JointVelocities v{};
    for (std::size_t j = 0; j < kJointCount; ++j) v[j] = std::stod(rows[cycle].at("cmd_" + std::string(kJoints[j].effector)));
    ASSERT_EQ(lines[i + 1].payload, effectorMessage(v) + std::string(kSyncMessage)) << "cycle " << cycle;
    ++cycle, ++checked;
  }
  EXPECT_EQ(checked, 300u);
  // The trainer's commands of the monitor capture.
  const auto monitor = transcript("monitor_stream.txt");
  std::vector<std::string> sent;
  for (const Line& l : monitor)
    if (l.from == 'C') sent.push_back(l.payload);
  ASSERT_GE(sent.size(), 4u);
  EXPECT_EQ(sent[0], ballCommand({1, 0, 0.042}, {0, 0, 0}));
  EXPECT_EQ(sent[1], moveAgentCommand(1, "Left", -2, 0.5, 0.4, 90));
  EXPECT_EQ(sent[2], playModeCommand("PlayOn"));
  EXPECT_EQ(sent[3], std::string(kRequestFullState));
}

TEST(SimSparkProtocol, FramesSurviveAnySplitOfTheByteStream) {
  const auto lines = transcript("agent_handshake.txt");
  std::string stream;
  for (const Line& l : lines) stream += encodeFrame(l.payload);
  EXPECT_EQ(encodeFrame("(syn)"), std::string("\0\0\0\5(syn)", 9));
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{1000}, stream.size()}) {
    FrameDecoder decoder;
    std::vector<std::string> got;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      decoder.feed(stream.data() + at, std::min(chunk, stream.size() - at));
      while (auto frame = decoder.next()) got.push_back(*frame);
    }
    ASSERT_EQ(got.size(), lines.size()) << "chunks of " << chunk;
    for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(got[i], lines[i].payload);
    EXPECT_EQ(decoder.pending(), 0u);
  }
  FrameDecoder half;
  const std::string frame = encodeFrame("(time (now 1))");
  half.feed(frame.data(), 7);
  EXPECT_FALSE(half.next().has_value());  // not yet: more bytes to come
  EXPECT_EQ(half.pending(), 7u);
}

TEST(SimSparkProtocol, BrokenInputIsAnErrorThatSaysWhatBroke) {
  const auto error = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const ProtocolError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error([] { parsePercept("(time (now 1.0)(HJ (n hj1) (ax 0)"); }).find("never closed"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(time (now 1.0)) junk"); }).find("outside parentheses"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(GS (t 0) (pm PlayOn))"); }).find("without (time"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(time (now 1))(HJ (n hj1) (ax abc))"); }).find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(time (now 1))(HJ (n llj7) (ax 0))"); }).find("llj7"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(time (now 1))(HJ (ax 0))"); }).find("no (n name)"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(time (now 1))(FRP (n xf) (c 0 0 0) (f 0 0 0))"); }).find("lf and rf"), std::string::npos);
  EXPECT_NE(error([] { parsePercept("(time (now 1))(GYR (n torso) (rt 1 2))"); }).find("lacks a rate"), std::string::npos);
  EXPECT_NE(error([] {
              FrameDecoder d;
              d.feed("\x7f\xff\xff\xff", 4);
              d.next();
            }).find("out of step"),
            std::string::npos);
  // What the agent does not use is skipped, whatever it holds.
  EXPECT_NO_THROW(parsePercept("(time (now 1))(hear 0.0 self hello)(See (B (pol 1 2 3)))"));
}

TEST(SimSparkProtocol, MonitorFullStatesGiveTheBallAndTheTorsoAsTheServerHadThem) {
  std::vector<MonitorState> states;
  for (const Line& l : transcript("monitor_stream.txt"))
    if (l.from == 'S') states.push_back(parseMonitorMessage(l.payload));
  ASSERT_EQ(states.size(), 10u);  // 3 before the commands, 5 after, the (reqfullstate) answer, one more
  // At connection: a full state. The robot stands where it was beamed, (-3, 0), facing +x.
  const MonitorState& first = states[0];
  ASSERT_TRUE(first.full);
  ASSERT_GT(first.play_modes.size(), 3u);
  EXPECT_EQ(first.play_modes[3], "PlayOn");
  EXPECT_EQ(first.play_modes.at(static_cast<std::size_t>(first.play_mode_index.value())), "BeforeKickOff");
  ASSERT_EQ(first.robots.size(), 1u);
  EXPECT_EQ(first.robots[0].uniform_number, 1);
  EXPECT_EQ(first.robots[0].team, "Left");
  const TorsoPose standing = torsoPose(first.robots[0].torso);
  EXPECT_NEAR(standing.position_m.x, -3.0, 0.01);
  EXPECT_NEAR(standing.position_m.y, 0.0, 0.01);
  EXPECT_NEAR(standing.heading_deg, 0.0, 1.0);
  EXPECT_GT(standing.up.z, 0.99);
  ASSERT_TRUE(first.ball_m.has_value());
  // Incremental messages: the time and, when it changes, the play mode; no poses.
  EXPECT_FALSE(states[1].full);
  EXPECT_FALSE(states[1].ball_m.has_value());
  EXPECT_EQ(states[3].play_mode_index, 3);  // the first message after (playMode PlayOn)
  EXPECT_DOUBLE_EQ(states[3].game_time_s, 0.02);
  // The (reqfullstate) answer, after (ball (pos 1 0 0.042)) and (move -2 0.5 0.4 90): exact poses.
  const MonitorState& answer = states[8];
  ASSERT_TRUE(answer.full);
  ASSERT_TRUE(answer.ball_m.has_value());
  EXPECT_DOUBLE_EQ(answer.ball_m->x, 1.0);
  EXPECT_DOUBLE_EQ(answer.ball_m->z, 0.0405725);
  const TorsoPose moved = torsoPose(answer.robots.at(0).torso);
  EXPECT_DOUBLE_EQ(moved.position_m.x, -1.99998);
  EXPECT_DOUBLE_EQ(moved.position_m.y, 0.5);
  EXPECT_DOUBLE_EQ(moved.position_m.z, 0.382242);
  EXPECT_NEAR(std::abs(moved.heading_deg), 180.0, 0.01);  // (move ... 90) faces -x
  EXPECT_THROW(parseMonitorMessage("((time 0))(XYZ 0 1)(())"), ProtocolError);
}

// Every body of the robot, in the server's order, as a pose in SkillForge's body frame: at the
// capture's start the robot stands at (-3, 0) facing +x with every joint at 0, so every body's
// orientation is the identity, and each sits where SimSpark's NAO has it.
TEST(SimSparkProtocol, AFullStateGivesAllTwentyThreeBodies) {
  const MonitorState first = parseMonitorMessage(transcript("monitor_stream.txt").at(0).payload);
  const MonitorRobot& robot = first.robots.at(0);
  ASSERT_EQ(robot.bodies.size(), kNaoBodyCount);
  const auto at = [&](const char* name) {
    for (std::size_t i = 0; i < kNaoBodyCount; ++i)
      if (std::string_view(kNaoBodyOrder[i]) == name) return bodyPose(robot.bodies[i]);
    throw std::logic_error(name);
  };
  for (std::size_t i = 0; i < kNaoBodyCount; ++i) {
    const Pose p = bodyPose(robot.bodies[i]);
    EXPECT_NEAR(std::abs(p.qw), 1.0, 1e-4) << kNaoBodyOrder[i];
    EXPECT_NEAR(std::hypot(p.qx, p.qy, p.qz), 0.0, 1e-2) << kNaoBodyOrder[i];
  }
  const Pose torso = at("torso"), head = at("head"), lfoot = at("lfoot"), rfoot = at("rfoot");
  EXPECT_NEAR(head.position_m.z - torso.position_m.z, 0.155, 2e-3);  // neck 0.09 + head 0.065
  EXPECT_NEAR(lfoot.position_m.y - torso.position_m.y, 0.055, 2e-3);  // the left foot on the left
  EXPECT_NEAR(rfoot.position_m.y - torso.position_m.y, -0.055, 2e-3);
  EXPECT_NEAR(lfoot.position_m.z - torso.position_m.z, -0.375, 3e-3);
  EXPECT_NEAR(at("lshoulder").position_m.y - torso.position_m.y, 0.098, 2e-3);
}

// A scene node with a broken transform is an error, not a pose.
TEST(SimSparkProtocol, AFullStateWithABrokenTransformSaysSo) {
  std::string message = transcript("monitor_stream.txt").at(0).payload;
  const std::size_t ball = message.find("models/soccerball.obj");
  const std::size_t slt = message.rfind("(SLT", ball);
  message.insert(message.find(')', slt), " 7");
  EXPECT_THROW(parseMonitorMessage(message), ProtocolError);
}

TEST(SimSparkProtocol, NumbersAreWrittenShortAndReadBackExactly) {
  EXPECT_EQ(protocolNumber(0.0), "0");
  EXPECT_EQ(protocolNumber(-0.0), "0");
  EXPECT_EQ(protocolNumber(-1.0), "-1");
  EXPECT_EQ(protocolNumber(0.5), "0.5");
  for (const double v : {0.1, 1.0 / 3.0, -6.1395, 1e-7, 12345.678901234})
    EXPECT_EQ(std::stod(protocolNumber(v)), v) << protocolNumber(v);
}

}  // namespace
}  // namespace skillforge::test
