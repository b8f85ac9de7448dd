#include "tree_kinematics.hpp"

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

namespace {

Eigen::Vector3d eigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d cross(const Eigen::Vector3d& c) {
  Eigen::Matrix3d m;
  m << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return m;
}

// A body's spatial inertia about a point at `c` from its centre (ground frame).
Eigen::Matrix<double, 6, 6> spatialInertia(double mass, const Eigen::Matrix3d& inertia_about_centre,
                                           const Eigen::Vector3d& c) {
  const Eigen::Matrix3d C = cross(c);
  Eigen::Matrix<double, 6, 6> I;
  I.topLeftCorner<3, 3>() = inertia_about_centre - mass * C * C;
  I.topRightCorner<3, 3>() = mass * C;
  I.bottomLeftCorner<3, 3>() = -mass * C;
  I.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace

TreeKinematics::TreeKinematics(const NaoSystem& nao) : nao_(nao) {
  const State& s = nao.defaultState();
  n_ = nao.matter.getNumMobilities();
  torso_u_ = nao.bodies[0].getFirstUIndex(s);
  ball_u_ = nao.ball.getFirstUIndex(s);
  const auto& model = naoBodies();
  body_u_.assign(model.size(), -1);
  ancestors_.resize(model.size());
  for (std::size_t i = 0; i < model.size(); ++i) {
    if (model[i].joint) body_u_[i] = nao.joint_u[*model[i].joint];
    for (int b = static_cast<int>(i); b > 0; b = model[std::size_t(b)].parent) ancestors_[i].push_back(b);
  }
  model_of_mobod_.assign(std::size_t(nao.matter.getNumBodies()), -1);
  for (std::size_t i = 0; i < model.size(); ++i) model_of_mobod_[nao.bodies[i].getMobilizedBodyIndex()] = int(i);
  model_of_mobod_[nao.ball.getMobilizedBodyIndex()] = -2;
  axis_.resize(model.size());
  anchor_.resize(model.size());
  composite_.resize(model.size());
  ball_inertia_ = 0.4 * kBallMass_kg * kBallRadius_m * kBallRadius_m;
}

void TreeKinematics::update(const State& state) {
  const auto& model = naoBodies();
  torso_origin_ = nao_.bodies[0].getBodyOriginLocation(state);
  ball_origin_ = nao_.ball.getBodyOriginLocation(state);
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Transform& X = nao_.bodies[i].getBodyTransform(state);
    const NaoBody& body = model[i];
    if (body.joint) {
      axis_[i] = X.R() * toSimTK(body.axis);
      anchor_[i] = X * (toSimTK(body.anchor_m) - toSimTK(body.centre_m));
    }
    // Its own inertia, then (children come after parents) its children's are added below.
    const MassProperties& mp = nao_.bodies[i].getBodyMassProperties(state);
    const Mat33 inertia_in_body(mp.calcInertia().asSymMat33());
    const Mat33 inertia = X.R() * inertia_in_body * ~X.R();
    Eigen::Matrix3d I;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) I(r, c) = inertia(r, c);
    composite_[i] = spatialInertia(mp.getMass(), I, eigen(X.p() - torso_origin_));
  }
  for (std::size_t i = model.size(); i-- > 1;) composite_[std::size_t(model[i].parent)] += composite_[i];
}

void TreeKinematics::massMatrix(Eigen::MatrixXd& M) const {
  M.setZero(n_, n_);
  const auto& model = naoBodies();
  // Motion subspaces about the torso's origin: a hinge turns about its axis through its anchor.
  std::vector<Motion> S(model.size());
  for (std::size_t i = 1; i < model.size(); ++i) {
    S[i].head<3>() = eigen(axis_[i]);
    S[i].tail<3>() = eigen(anchor_[i] - torso_origin_).cross(eigen(axis_[i]));
  }
  // Hinges: M_ij = S_i . I_c(deeper) S_j for i an ancestor of j (or j itself).
  for (std::size_t j = 1; j < model.size(); ++j) {
    const Motion force = composite_[j] * S[j];
    for (const int i : ancestors_[j]) {
      const double value = S[std::size_t(i)].dot(force);
      M(body_u_[std::size_t(i)], body_u_[j]) = value;
      M(body_u_[j], body_u_[std::size_t(i)]) = value;
    }
    // The torso's angular and linear speeds (rotation about, and motion of, its origin).
    for (int k = 0; k < 6; ++k) {
      M(torso_u_ + k, body_u_[j]) = force[k];
      M(body_u_[j], torso_u_ + k) = force[k];
    }
  }
  M.block(torso_u_, torso_u_, 6, 6) = composite_[0];
  // The ball: a sphere about its centre.
  for (int k = 0; k < 3; ++k) {
    M(ball_u_ + k, ball_u_ + k) = ball_inertia_;
    M(ball_u_ + 3 + k, ball_u_ + 3 + k) = kBallMass_kg;
  }
}

void TreeKinematics::addPointVelocityRow(MobilizedBodyIndex body, const Vec3& point, const Vec3& direction,
                                         double sign, Eigen::Ref<Eigen::RowVectorXd> row) const {
  const int model_body = model_of_mobod_[body];
  if (model_body == -1) return;  // the ground
  // d . (omega x r + v) = omega . (r x d) + v . d
  const Vec3 origin = model_body == -2 ? ball_origin_ : torso_origin_;
  const int root_u = model_body == -2 ? ball_u_ : torso_u_;
  const Vec3 moment = cross(point - origin, direction);
  for (int k = 0; k < 3; ++k) {
    row[root_u + k] += sign * moment[k];
    row[root_u + 3 + k] += sign * direction[k];
  }
  if (model_body == -2) return;
  for (const int i : ancestors_[std::size_t(model_body)])
    row[body_u_[std::size_t(i)]] += sign * dot(axis_[std::size_t(i)], cross(point - anchor_[std::size_t(i)], direction));
}

}  // namespace skillforge::simbody
