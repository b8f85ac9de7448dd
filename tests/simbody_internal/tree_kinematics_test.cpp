// The hand-written mass matrix and contact Jacobians against Simbody's own, at random poses.
#include <gtest/gtest.h>

#include <skillforge/random.hpp>

#include "tree_kinematics.hpp"

namespace skillforge::simbody {
namespace {

using SimTK::Vec3;

// A pose with every joint somewhere in its range, the torso tilted and turned, moving.
SimTK::State randomPose(const NaoSystem& nao, Random& random) {
  SimTK::State state = nao.defaultState();
  for (std::size_t j = 0; j < kJointCount; ++j)
    state.updQ()[nao.joint_q[j]] =
        (kJoints[j].min_deg + random.uniform() * (kJoints[j].max_deg - kJoints[j].min_deg)) * SimTK::Pi / 180;
  nao.bodies[0].setQToFitTransform(
      state, SimTK::Transform(SimTK::Rotation(SimTK::BodyRotationSequence, random.uniform(), SimTK::XAxis,
                                              random.uniform(), SimTK::YAxis, 6 * random.uniform(), SimTK::ZAxis),
                              Vec3(3 * random.uniform(), -2 * random.uniform(), 0.3 + random.uniform())));
  nao.ball.setQToFitTransform(state, SimTK::Transform(Vec3(random.uniform(), random.uniform(), 0.1)));
  for (int k = 0; k < state.getNU(); ++k) state.updU()[k] = random.normal();
  nao.system.realize(state, SimTK::Stage::Velocity);
  return state;
}

TEST(TreeKinematics, MassMatrixIsSimbodys) {
  NaoSystem nao;
  nao.finish();
  TreeKinematics tree(nao);
  Random random(11);
  for (int trial = 0; trial < 10; ++trial) {
    const SimTK::State state = randomPose(nao, random);
    tree.update(state);
    Eigen::MatrixXd mine;
    tree.massMatrix(mine);
    SimTK::Matrix theirs;
    nao.matter.calcM(state, theirs);
    ASSERT_EQ(mine.rows(), theirs.nrow());
    for (int r = 0; r < theirs.nrow(); ++r)
      for (int c = 0; c < theirs.ncol(); ++c) ASSERT_NEAR(mine(r, c), theirs(r, c), 1e-12) << r << ", " << c;
  }
}

TEST(TreeKinematics, PointVelocityRowsAreSimbodysStationJacobians) {
  NaoSystem nao;
  nao.finish();
  TreeKinematics tree(nao);
  Random random(12);
  const int n = nao.matter.getNumMobilities();
  for (int trial = 0; trial < 10; ++trial) {
    const SimTK::State state = randomPose(nao, random);
    tree.update(state);
    std::vector<SimTK::MobilizedBodyIndex> bodies;
    for (const auto& b : nao.bodies) bodies.push_back(b.getMobilizedBodyIndex());
    bodies.push_back(nao.ball.getMobilizedBodyIndex());
    for (const SimTK::MobilizedBodyIndex body : bodies) {
      const Vec3 point(random.normal(), random.normal(), random.normal());
      const Vec3 direction = Vec3(random.normal(), random.normal(), random.normal()).normalize();
      Eigen::RowVectorXd mine = Eigen::RowVectorXd::Zero(n);
      tree.addPointVelocityRow(body, point, direction, 1.0, mine);
      const auto& mobod = nao.matter.getMobilizedBody(body);
      SimTK::RowVector_<Vec3> theirs;
      nao.matter.calcStationJacobian(state, body, mobod.findStationAtGroundPoint(state, point), theirs);
      for (int k = 0; k < n; ++k) ASSERT_NEAR(mine[k], SimTK::dot(direction, theirs[k]), 1e-12) << "body " << body << " u " << k;
    }
  }
}

}  // namespace
}  // namespace skillforge::simbody
