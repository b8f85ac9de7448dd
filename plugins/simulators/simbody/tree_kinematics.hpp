// The NAO's mass matrix and contact Jacobian rows computed from the body poses, for this tree
// (a free torso, 22 hinges, a free ball) instead of by Simbody's general O(n) passes per column:
// the two were a quarter of a fast-mode step. Checked against Simbody's own in a test.
//
// Generalized speeds follow Simbody's: a free body has its angular velocity then its origin's
// velocity, both in the ground frame; a hinge has its angle's rate.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "nao_system.hpp"

namespace skillforge::simbody {

class TreeKinematics {
 public:
  explicit TreeKinematics(const NaoSystem& nao);  // after nao.finish()

  // Reads the body poses of `state` (realized to Position).
  void update(const SimTK::State& state);

  // The full mass matrix, n x n, n = the system's mobilities.
  void massMatrix(Eigen::MatrixXd& M) const;

  // The row d . (v_a(p) - v_b(p)) for the point p on bodies a and b (MobilizedBodyIndex; Ground
  // contributes nothing), added into `row`.
  void addPointVelocityRow(SimTK::MobilizedBodyIndex body, const SimTK::Vec3& point,
                           const SimTK::Vec3& direction, double sign, Eigen::Ref<Eigen::RowVectorXd> row) const;

 private:
  using Spatial = Eigen::Matrix<double, 6, 6>;  // (angular, linear) about the torso's origin
  using Motion = Eigen::Matrix<double, 6, 1>;

  const NaoSystem& nao_;
  int n_ = 0;
  int torso_u_ = 0, ball_u_ = 0;
  std::vector<int> body_u_;                 // by model body: its hinge's speed index (-1: torso)
  std::vector<int> model_of_mobod_;         // MobilizedBodyIndex -> model body, -1 ground, -2 ball
  std::vector<std::vector<int>> ancestors_; // by model body: itself and its ancestors with hinges

  // From update():
  SimTK::Vec3 torso_origin_, ball_origin_;
  std::vector<SimTK::Vec3> axis_, anchor_;  // by model body: its hinge in the ground frame
  std::vector<Spatial> composite_;          // by model body: its subtree's inertia
  double ball_inertia_ = 0;
};

}  // namespace skillforge::simbody
