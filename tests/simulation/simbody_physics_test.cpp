// Real physics on the Simbody NAO: what users rely on when they run or optimize a behaviour.
// Tolerances are generous; each still fails if the robot falls, sinks or the kick goes nowhere.
#include <cmath>

#include "simbody_fixture.hpp"

namespace skillforge::test {
namespace {

constexpr double kNaoMass_kg = 4.607;

TEST(SimbodyPhysics, StandingPoseHoldsTenSecondsInFastMode) {
  Experiments e;
  const auto d = e.runOne(experimentConfig("stand.xml", "waitBefore = 0.0; waitAfter = 10.0; endWhenStill = false;"));
  EXPECT_EQ(d.failure, "");
  EXPECT_FALSE(d.fell);
  EXPECT_GE(d.simulation_time_s, 10.0);
  EXPECT_GT(d.agent_final_position_m.z, 0.33);  // torso centre: standing with bent knees is ~0.37
  EXPECT_LT(std::hypot(d.agent_displacement_m.x, d.agent_displacement_m.y), 0.05);  // no creeping
}

TEST(SimbodyPhysics, StandingPoseHoldsInCompliantMode) {
  Experiments e;
  const auto d = e.runOne(experimentConfig("stand.xml", "waitBefore = 0.0; waitAfter = 3.0; endWhenStill = false;",
                                           "mode = \"compliant\";"));
  EXPECT_EQ(d.failure, "");
  EXPECT_FALSE(d.fell);
  EXPECT_GT(d.agent_final_position_m.z, 0.33);
}

TEST(SimbodyPhysics, FeetCarryTheWholeModelsWeight) {
  // Standing still, the feet carry m g: this weighs the model the simulator really built.
  Experiments e;
  double last_total = 0;
  e.run(experimentConfig("stand.xml", "waitBefore = 0.0; waitAfter = 2.0; endWhenStill = false;"), 1,
        [&](const Simulator&, const Perception& p, const GroundTruth&, const JointVelocities&) {
          last_total = p.left_foot.force_n.z + p.right_foot.force_n.z;
        });
  EXPECT_NEAR(last_total / 9.81, kNaoMass_kg, 0.01 * kNaoMass_kg);
}

// A forward kick, noise-free: the robot stays up and the ball goes at least `metres` ahead,
// no more than a fifth of that aside.
void expectForwardKick(const std::string& behaviour, double metres) {
  Experiments e;
  const auto d = e.runOne(experimentConfig(behaviour, kForwardKickExperiment));
  EXPECT_EQ(d.failure, "");
  EXPECT_FALSE(d.fell);
  EXPECT_GE(d.ball_displacement_m.x, metres);
  EXPECT_LT(std::abs(d.ball_displacement_m.y), 0.2 * d.ball_displacement_m.x);
}

TEST(SimbodyPhysics, HandMadeForwardKickSendsTheBallForwardWithoutFalling) {
  expectForwardKick("forward_kick_right.xml", 2.0);
}

TEST(SimbodyPhysics, TheStrongestForwardKickSendsTheBallFourMetresWithoutFalling) {
  // behaviors/forward_kick_right_max.xml, the start of the distance kicks (docs/results.md).
  expectForwardKick("forward_kick_right_max.xml", 4.0);
}

TEST(SimbodyPhysics, HandMadeSideKickSendsTheBallSidewaysWithoutFalling) {
  Experiments e;
  const auto d = e.runOne(experimentConfig("side_kick_left.xml", kSideKickExperiment));
  EXPECT_EQ(d.failure, "");
  EXPECT_FALSE(d.fell);
  EXPECT_GE(d.ball_displacement_m.y, 1.0);
  EXPECT_LT(std::abs(d.ball_displacement_m.x), d.ball_displacement_m.y);
}

TEST(SimbodyPhysics, SideKickInCompliantModeAgreesWithTheFastMode) {
  // The reference mode: a result of the fast mode that it does not reproduce is an artefact.
  Experiments e;
  const auto compliant = e.runOne(experimentConfig("side_kick_left.xml", kSideKickExperiment, "mode = \"compliant\";"));
  const auto fast = e.runOne(experimentConfig("side_kick_left.xml", kSideKickExperiment));
  EXPECT_EQ(compliant.failure, "");
  EXPECT_FALSE(compliant.fell);
  EXPECT_GE(compliant.ball_displacement_m.y, 1.0);
  EXPECT_NEAR(compliant.ball_displacement_m.y, fast.ball_displacement_m.y, 0.3 * fast.ball_displacement_m.y);
}

TEST(SimbodyPhysics, GyroStabilizationEndsWithinTwoSecondsOfTheBeam) {
  Experiments e;
  const auto d = e.runOne(experimentConfig("stand.xml", "useGyroStabilization = true; waitAfter = 0.0;"));
  EXPECT_EQ(d.failure, "");
  EXPECT_TRUE(d.stabilized);
  EXPECT_LE(d.stabilization_time_s, 2.0);
  EXPECT_LT(d.max_tilt_deg, 10.0);  // standing: nowhere near a fall
}

TEST(SimbodyPhysics, ABehaviourThatThrowsTheRobotOverIsDetectedAsFallen) {
  const auto dir = testDir();
  writeConfig(dir, "throw_over.xml",
              "<behavior name=\"ThrowOver\" type=\"SlotBehavior\">\n"
              "  <slot delta=\"0.15\"><move id=\"llj3\" angle=\"90\"/><move id=\"rlj3\" angle=\"90\"/>\n"
              "    <move id=\"llj5\" angle=\"-45\"/><move id=\"rlj5\" angle=\"-45\"/></slot>\n"
              "</behavior>\n");
  Experiments e;
  const std::string config = "behaviour = { file = \"" + (dir / "throw_over.xml").string() + "\"; };\n"
                             "experiment = { waitBefore = 0.2; waitAfter = 3.0; };\n";
  const auto d = e.runOne(config);
  EXPECT_EQ(d.failure, "");
  EXPECT_TRUE(d.fell);
  EXPECT_LT(d.agent_final_position_m.z, 0.25);
  EXPECT_GT(d.max_tilt_deg, 30.0);  // standing stays under 10
}

// A simulator with the ball at `position`, moving at `velocity`, and the robot 5 m away.
std::unique_ptr<Simulator> ballAlone(Experiments& e, const Vec3& position, const Vec3& velocity) {
  auto sim = e.load(experimentConfig("stand.xml", "waitBefore = 0.0; waitAfter = 0.0;")).makeSimulator(1);
  sim->reset(1);
  sim->beamAgent(-5, 0, 0);
  sim->placeBall(position, velocity);
  return sim;
}

TEST(SimbodyPhysics, AKickedBallRollsAndStops) {
  // SimSpark's ball sent at 3 m/s stops after about 2 m (simspark-captures/ball_roll.csv).
  Experiments e;
  const auto sim = ballAlone(e, {0, 0, 0.042}, {3, 0, 0});
  JointVelocities still{};
  for (int k = 0; k < 500; ++k) sim->step(still);
  const GroundTruth g = sim->groundTruth();
  EXPECT_NEAR(g.ball_position_m.x, 2.03, 0.3);
  EXPECT_NEAR(g.ball_position_m.y, 0.0, 0.01);
  EXPECT_LT(std::hypot(g.ball_velocity_m_s.x, g.ball_velocity_m_s.y), 0.02);
}

TEST(SimbodyPhysics, ABouncingBallSettlesOnTheFloor) {
  // Dropped from 0.3 m (it lands at 2.4 m/s), the ball bounces lower each time and then rests:
  // a bounce must not put energy in, or a chipped ball would hop on instead of rolling.
  Experiments e;
  const auto sim = ballAlone(e, {0, 0, 0.3}, {0.5, 0, 0});
  JointVelocities still{};
  double highest_after_first_bounce = 0, lowest = 1;
  bool bounced = false;
  for (int k = 0; k < 150; ++k) {
    sim->step(still);
    const GroundTruth g = sim->groundTruth();
    lowest = std::min(lowest, g.ball_position_m.z);
    bounced = bounced || g.ball_velocity_m_s.z > 0.5;
    if (bounced) highest_after_first_bounce = std::max(highest_after_first_bounce, g.ball_position_m.z);
  }
  EXPECT_TRUE(bounced);                                 // restitution 0.8 above 0.8 m/s
  EXPECT_LT(highest_after_first_bounce, 0.042 + 0.8 * 0.8 * (0.3 - 0.042) + 0.01);  // e^2 of the drop
  EXPECT_GT(lowest, 0.035);                             // it does not sink into the floor
  const GroundTruth g = sim->groundTruth();
  EXPECT_NEAR(g.ball_position_m.z, 0.042, 0.002);
  EXPECT_LT(std::abs(g.ball_velocity_m_s.z), 0.05);
}

}  // namespace
}  // namespace skillforge::test
