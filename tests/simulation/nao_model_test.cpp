// The NAO's data as SimSpark's rsg files give it.
#include <cmath>
#include <gtest/gtest.h>

#include "nao_model.hpp"

namespace skillforge::nao {
namespace {

TEST(NaoModel, TotalMassIsSimSparksNao) { EXPECT_NEAR(naoTotalMass_kg(), 4.607, 0.01 * 4.607); }

TEST(NaoModel, EveryJointMovesExactlyOneBodyWithAUnitAxis) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const NaoBody& body = naoBodies()[bodyOfJoint(j)];
    EXPECT_NEAR(std::sqrt(body.axis.x * body.axis.x + body.axis.y * body.axis.y + body.axis.z * body.axis.z), 1.0,
                1e-12)
        << kJoints[j].name;
    EXPECT_LT(body.parent, static_cast<int>(bodyOfJoint(j))) << "a parent comes before its child";
  }
}

TEST(NaoModel, HipYawPitchTurnsAboutItsFortyFiveDegreeAxis) {
  const NaoBody& left = naoBodies()[bodyOfJoint(*jointIndex("llj1"))];
  const NaoBody& right = naoBodies()[bodyOfJoint(*jointIndex("rlj1"))];
  // naoleg.rsg's lj1_axis (-0.7071, 0, -+0.7071) in the robot frame: down and to the side, so the
  // joint's -90..1 deg turn a toe outward.
  EXPECT_NEAR(left.axis.y, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(left.axis.z, -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(right.axis.y, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(right.axis.z, std::sqrt(0.5), 1e-9);
}

TEST(NaoModel, StandingStraightTheSoleIsWhereSimSparkPutsIt) {
  // SimSpark: torso centre 0.385 m above the soles with every joint at 0.
  const NaoBody& foot = naoBodies()[bodyOfJoint(*jointIndex("llj6"))];
  EXPECT_NEAR(-(foot.centre_m.z - foot.box_size_m.z / 2), 0.385, 1e-9);
}

}  // namespace
}  // namespace skillforge::simbody
