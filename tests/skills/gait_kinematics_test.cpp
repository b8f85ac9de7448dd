// The gait model's leg kinematics and foot trajectories, without a simulator.
#include <gtest/gtest.h>

#include <cmath>

#include "gait_pattern.hpp"
#include "leg_kinematics.hpp"

namespace skillforge::gait {
namespace {

TEST(LegKinematics, StandPoseIsTheAnkleUnderTheHip) {
  // The stand pose (hip 20, knee -40, ankle 20) puts the ankle 0.2067 m below the hip, 7 mm
  // ahead, sole flat and straight.
  const FootPlacement foot = legForward(Side::Left, {0, 0, 20, -40, 20, 0}, 0);
  EXPECT_NEAR(foot.x_m, 0.02 * std::sin(20 * M_PI / 180), 1e-9);
  EXPECT_NEAR(foot.z_m, -0.22 * std::cos(20 * M_PI / 180), 1e-9);
  EXPECT_NEAR(foot.y_m, 0, 1e-12);
  const LegAngles back = legInverse(Side::Left, foot, 0);
  const LegAngles stand{0, 0, 20, -40, 20, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(back[i], stand[i], 1e-6) << "joint " << i + 1;
}

TEST(LegKinematics, InverseThenForwardGivesThePlacement) {
  for (const Side side : {Side::Left, Side::Right})
    for (double lean : {0.0, 10.0})
      for (double x : {-0.05, 0.0, 0.06})
        for (double y : {-0.04, 0.0, 0.03})
          for (double z : {-0.19, -0.16})  // within reach: at most 0.22 m from the hip
            for (double yaw : {0.0, 15.0}) {
              const FootPlacement want{x, y, z, side == Side::Left ? yaw : -yaw};  // toes out
              const FootPlacement got = legForward(side, legInverse(side, want, lean), lean);
              EXPECT_NEAR(got.x_m, want.x_m, 1e-6);
              EXPECT_NEAR(got.y_m, want.y_m, 1e-6);
              EXPECT_NEAR(got.z_m, want.z_m, 1e-6);
              // Leaning, a rolled leg needs a little inward yaw to keep the sole straight, which
              // the hip yaw-pitch joint cannot make: the IK leaves it out.
              EXPECT_NEAR(got.yaw_deg, want.yaw_deg, lean == 0 ? 1e-3 : 2.5);
            }
}

TEST(LegKinematics, TheLegsMirrorEachOther) {
  const FootPlacement left{0.03, 0.02, -0.19, -10};
  const FootPlacement right{0.03, -0.02, -0.19, 10};
  const LegAngles l = legInverse(Side::Left, left, 5), r = legInverse(Side::Right, right, 5);
  EXPECT_NEAR(l[0], r[0], 1e-6);   // hip yaw-pitch: the same for mirrored feet
  EXPECT_NEAR(l[1], -r[1], 1e-6);  // rolls change sign
  EXPECT_NEAR(l[2], r[2], 1e-6);
  EXPECT_NEAR(l[3], r[3], 1e-6);
  EXPECT_NEAR(l[4], r[4], 1e-6);
  EXPECT_NEAR(l[5], -r[5], 1e-6);
}

TEST(LegKinematics, AToeTurnedInwardIsLeftOut) {
  // The hip yaw-pitch joint only turns a toe outward (naoleg.rsg's axis; the server's twin
  // turns the left foot 22 deg counter-clockwise at llj1 = -30).
  const LegAngles inward = legInverse(Side::Left, {0, 0, -0.19, -10}, 0);
  EXPECT_EQ(inward[0], 1);  // as far inward as the joint goes
  const LegAngles outward = legInverse(Side::Left, {0, 0, -0.19, 10}, 0);
  EXPECT_LT(outward[0], -5);
  EXPECT_NEAR(legForward(Side::Left, outward, 0).yaw_deg, 10, 1e-6);
}

TEST(GaitPattern, OneCycleEndsWithTheFeetAtTheirTargetsOnTheGround) {
  GaitParameters p;
  p.step_x_m = 0.03;
  p.cycles = 2;
  const FeetPlacement start{{0, 0, -p.hip_height_m, 0}, {0, 0, -p.hip_height_m, 0}};
  const GaitPattern pattern(p, start);
  EXPECT_DOUBLE_EQ(pattern.duration_s(), 4 * p.step_time_s);
  const FeetPlacement end = pattern.at(pattern.duration_s());
  EXPECT_NEAR(end.left.x_m, -0.03, 1e-12);  // the right leg swung last: it is ahead
  EXPECT_NEAR(end.right.x_m, 0.03, 1e-12);
  EXPECT_NEAR(end.left.z_m, -p.hip_height_m, 1e-12);
  EXPECT_NEAR(end.right.z_m, -p.hip_height_m, 1e-12);
  // Mid-swing of the first step: the left foot is up, the right one down.
  const FeetPlacement mid = pattern.at(p.step_time_s / 2);
  EXPECT_NEAR(mid.left.z_m, -p.hip_height_m + p.step_height_m, 1e-3);
  EXPECT_NEAR(mid.right.z_m, -p.hip_height_m, 1e-12);
}

TEST(GaitPattern, SideStepsAndTurnsLeadWithTheLegThatCanOpen) {
  GaitParameters p;
  p.step_y_m = -0.05;
  EXPECT_FALSE(GaitPattern(p, {}).leftLeads());  // to the right: the right leg opens
  p.step_y_m = 0;
  p.turn_deg = 20;
  EXPECT_TRUE(GaitPattern(p, {}).leftLeads());  // counter-clockwise: the left toe turns out
  p.turn_deg = -20;
  const GaitPattern clockwise(p, {});
  EXPECT_FALSE(clockwise.leftLeads());
  const FeetPlacement opened = clockwise.at(p.step_time_s);
  EXPECT_NEAR(opened.right.yaw_deg, -10, 1e-9);
  EXPECT_NEAR(opened.left.yaw_deg, 10, 1e-9);
  const FeetPlacement closed = clockwise.at(2 * p.step_time_s);
  EXPECT_NEAR(closed.left.yaw_deg, 0, 1e-9);
  EXPECT_NEAR(closed.right.yaw_deg, 0, 1e-9);
}

}  // namespace
}  // namespace skillforge::gait
