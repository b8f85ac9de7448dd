#include "velocity_stepper.hpp"

#include "foot_pressure.hpp"

#include <algorithm>
#include <cmath>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

namespace {

constexpr int kJoints = static_cast<int>(kJointCount);
constexpr int kMaxContactRows = 3 * 64;  // more contacts than this are left out
constexpr int kMaxRows = kMaxContactRows + kJoints;  // and a stop row per saturated joint
constexpr int kLimitSlot = 3 * kMaxContactIds;
constexpr double kLimitMargin_rad = 0.1;
constexpr double kActiveSetTolerance_rad_s = 1e-9;
constexpr int kSaturationPasses = static_cast<int>(kJointCount) + 1;  // each pass pins at least one more

double jointMin_rad(std::size_t j) { return skillforge::kJoints[j].min_deg * Pi / 180; }
double jointMax_rad(std::size_t j) { return skillforge::kJoints[j].max_deg * Pi / 180; }

// Two unit vectors spanning the plane normal to n.
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 seed = std::abs(n[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  t1 = (seed - dot(seed, n) * n).normalize();
  t2 = cross(n, t1);
}

}  // namespace

VelocityStepper::VelocityStepper(const VelocityStepperParams& params) : params_(params) {
  if (params.compliant_contact)
    compliant_ = std::make_unique<CompliantContact>(
        nao_, CompliantContactParams{params.ground_friction, params.ball_restitution});
  nao_.finish();
  if (compliant_) compliant_->finish();
  tree_ = std::make_unique<TreeKinematics>(nao_);
  state_ = nao_.defaultState();
  n_ = nao_.matter.getNumMobilities();
  J_.setZero(kMaxRows, n_);
  M_.setZero(n_, n_);
  v_.setZero(n_);
  lambda_.setZero(kMaxRows);
  offset_.setZero(kMaxRows);
  w_.setZero(kMaxRows);
  joint_of_coordinate_.assign(std::size_t(n_), -1);
  for (std::size_t j = 0; j < kJointCount; ++j) joint_of_coordinate_[std::size_t(int(nao_.joint_u[j]))] = int(j);
  warm_.assign(kLimitSlot + 2 * kJoints, 0.0);
  rows_.reserve(kMaxRows);
  contacts_.reserve(64);
  u_.resize(n_);
  qdot_.resize(state_.getNQ());
}

// The normal and two tangent rows of a contact: the relative velocity of the two bodies' points
// at the contact along each direction. One station Jacobian per body serves all three.
void VelocityStepper::changed() {
  std::fill(warm_.begin(), warm_.end(), 0.0);
  readings_ = CycleReadings{};
}

// The normal and two tangent rows of a contact: the relative velocity of the two bodies' points
// at the contact along each direction.
void VelocityStepper::contactRows(const Contact& contact, const Vec3 (&directions)[3], int first_row) {
  for (int d = 0; d < 3; ++d) {
    auto row = J_.row(first_row + d);
    row.setZero();
    tree_->addPointVelocityRow(contact.body_a, contact.point_m, directions[d], 1.0, row);
    tree_->addPointVelocityRow(contact.body_b, contact.point_m, directions[d], -1.0, row);
  }
}

void VelocityStepper::addContactRows(const Contact& contact, double h) {
  if (rows_.size() + 3 > static_cast<std::size_t>(kMaxContactRows)) {
    contact_first_row_.push_back(-1);
    return;
  }
  const bool with_ball = contact.kind != ContactKind::RobotGround;
  const double mu = contact.kind == ContactKind::RobotGround ? params_.ground_friction
                    : contact.kind == ContactKind::BallGround ? params_.ball_ground_friction
                                                               : params_.ball_robot_friction;
  const int normal = static_cast<int>(rows_.size());
  contact_first_row_.push_back(normal);
  Vec3 directions[3] = {contact.normal, Vec3(0), Vec3(0)};
  tangents(contact.normal, directions[1], directions[2]);
  contactRows(contact, directions, normal);

  double target;
  if (contact.gap_m > 0)
    target = -contact.gap_m / h;  // may close the gap, not more
  else
    target = params_.penetration_recovery * std::max(0.0, -contact.gap_m - params_.penetration_slop_m) / h;
  if (with_ball && params_.ball_restitution > 0) target = std::max(target, bounceTarget(contact, normal, h));

  // ODE's force-dependent slip: the surfaces slide at slip x tangential force, an impulse over h.
  const double compliance = contact.kind == ContactKind::RobotGround ? params_.ground_slip / h : 0.0;
  const double softness = contact.kind == ContactKind::RobotGround ? params_.ground_softness / h : 0.0;
  rows_.push_back({target, -1, 0, softness, 3 * contact.id});
  rows_.push_back({0, normal, mu, compliance, 3 * contact.id + 1});
  rows_.push_back({0, normal, mu, compliance, 3 * contact.id + 2});
}

// The speed apart after the ball strikes within this step, or -infinity if it does not.
// A foot, driven by its motors, strikes from the speculative gap: the ball leaves at the speed
// the elastic hit gives it. Off the floor the ball must not gain energy: bouncing at e times
// the approach from the gap (the floor still up to a step's travel away) lifted it higher at
// every bounce, and a kicked ball hopped on for ever instead of settling into a roll. So it
// leaves the step with the energy the bounce leaves it: e^2 of its kinetic energy at impact.
double VelocityStepper::bounceTarget(const Contact& contact, int normal_row, double h) const {
  const double approach = J_.row(normal_row).dot(v_);  // < 0: closing, unconstrained
  if (contact.gap_m > -approach * h) return -Infinity;                // no contact within the step
  const double e = params_.ball_restitution;
  if (contact.kind != ContactKind::BallGround)
    return approach < -params_.restitution_min_speed_m_s ? -e * approach : -Infinity;
  const double g = kGravity_m_s2, gap = std::max(0.0, contact.gap_m);
  const double before = approach + g * h;  // the ball's speed along the normal as the step began
  const double impact = std::sqrt(before * before + 2 * g * gap);
  if (impact < params_.restitution_min_speed_m_s) return -Infinity;
  // After the step: height gap + v h and speed v, with v^2 / 2 + g (gap + v h) = (e impact)^2 / 2.
  const double radicand = g * g * h * h + e * e * impact * impact - 2 * g * gap;
  return radicand > 0 ? -g * h + std::sqrt(radicand) : -Infinity;
}

void VelocityStepper::cycle(const JointVelocities& command, double cycle_s) {
  nao_.system.realize(state_, Stage::Velocity);
  const Vec3 torso_velocity_before = nao_.bodies[0].getBodyOriginVelocity(state_);
  const int substeps = compliant_ ? std::max(1, int(std::lround(cycle_s / params_.compliant_step_s))) : 1;
  for (int k = 0; k < substeps; ++k) step(command, cycle_s / substeps);
  readings_.torso_acceleration_m_s2 =
      (nao_.bodies[0].getBodyOriginVelocity(state_) - torso_velocity_before) / cycle_s;
  if (compliant_) {
    nao_.system.realize(state_, Stage::Dynamics);
    compliant_->measureFeet(state_, readings_.left_foot, readings_.right_foot);
  } else {
    measureFeet(cycle_s);
  }
}

void VelocityStepper::step(const JointVelocities& command, double h) {
  const MultibodySystem& system = nao_.system;
  system.realize(state_, Stage::Acceleration);  // compliant contact forces are in udot

  // The unconstrained velocity: gravity and the velocity-dependent forces over one step.
  const Vector& u = state_.getU();
  const Vector& udot = state_.getUDot();
  for (int k = 0; k < n_; ++k) v_[k] = u[k] + h * udot[k];
  {  // the ball's drag, implicitly (it cannot reverse a velocity)
    const int first = nao_.ball.getFirstUIndex(state_);
    const double inertia = 0.4 * kBallMass_kg * kBallRadius_m * kBallRadius_m;
    for (int k = 0; k < 3; ++k) v_[first + k] /= 1 + h * params_.ball_angular_drag / inertia;
    for (int k = 3; k < 6; ++k) v_[first + k] /= 1 + h * params_.ball_linear_drag / kBallMass_kg;
  }

  tree_->update(state_);
  tree_->massMatrix(M_);

  rows_.clear();
  contact_first_row_.clear();
  contacts_.clear();
  if (!compliant_) detectContacts(nao_, state_, params_.margins, contacts_);
  for (const Contact& contact : contacts_) addContactRows(contact, h);

  // Motor targets, never past a limit: a joint at a stop is held there (ODE's stops, simplified).
  const Vector& q = state_.getQ();
  JointVelocities target{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const double angle = q[nao_.joint_q[j]];
    const double lo = jointMin_rad(j), hi = jointMax_rad(j);
    const double recover = params_.penetration_recovery / h;
    const double slowest = angle < lo ? (lo - angle) * recover : (lo - angle) / h;
    const double fastest = angle > hi ? (hi - angle) * recover : (hi - angle) / h;
    target[j] = std::clamp(command[j], slowest, fastest);
  }
  solve(target, h * params_.motor_torque_limit_Nm, h);

  // Integrate: the new velocities, then the positions with them.
  for (int k = 0; k < n_; ++k) u_[k] = v_[k];
  state_.updU() = u_;
  nao_.matter.multiplyByN(state_, false, u_, qdot_);
  state_.updQ() += h * qdot_;
  nao_.matter.normalizeQuaternions(state_);
  state_.updTime() += h;
  system.realize(state_, Stage::Velocity);
}

// Motor rows are equalities v+_E = t_E on the joint speeds (E). With Delta = v+ - v*:
//   M_rr Delta_r + M_rE Delta_E = J_rT lambda + p      (p: impulses of saturated motors)
//   lambda_E = M_Er Delta_r + M_EE Delta_E - J_ET lambda
// so the contact velocities are w = offset + S lambda with S = J_r M_rr^-1 J_rT.
void VelocityStepper::solve(const JointVelocities& motor_target, double motor_impulse, double h) {
  int m = static_cast<int>(rows_.size());
  for (int i = 0; i < m; ++i) lambda_[i] = warm_[static_cast<std::size_t>(rows_[static_cast<std::size_t>(i)].cache)];
  std::array<bool, kJointCount> saturated{};
  std::array<double, kJointCount> fixed_impulse{};
  const Eigen::VectorXd v_star = v_;
  const int contact_rows = m;

  for (int pass = 0; pass < kSaturationPasses; ++pass) {
    // A joint its motor cannot hold still has its stops.
    rows_.resize(std::size_t(contact_rows));
    m = contact_rows;
    for (std::size_t j = 0; j < kJointCount; ++j)
      if (saturated[j]) m = addStopRows(j, m, h);
    free_.clear();
    prescribed_.clear();
    // A motor prescribes its joint's speed unless it is saturated: then its impulse is fixed.
    for (int k = 0; k < n_; ++k) {
      const int joint = joint_of_coordinate_[std::size_t(k)];
      (joint >= 0 && !saturated[std::size_t(joint)] ? prescribed_ : free_).push_back(k);
    }
    const int nr = static_cast<int>(free_.size()), ne = static_cast<int>(prescribed_.size());
    M_rr_.resize(nr, nr);
    M_rE_.resize(nr, ne);
    J_r_.resize(m, nr);
    J_E_.resize(m, ne);
    Eigen::VectorXd delta_E(ne), rhs_r(nr), target_E(ne);
    for (int a = 0; a < nr; ++a) {
      const int ka = free_[std::size_t(a)];
      for (int b = 0; b < nr; ++b) M_rr_(a, b) = M_(ka, free_[std::size_t(b)]);
      for (int b = 0; b < ne; ++b) M_rE_(a, b) = M_(ka, prescribed_[std::size_t(b)]);
      for (int i = 0; i < m; ++i) J_r_(i, a) = J_(i, ka);
      const int joint = joint_of_coordinate_[std::size_t(ka)];
      rhs_r[a] = joint >= 0 ? fixed_impulse[std::size_t(joint)] : 0.0;
    }
    for (int b = 0; b < ne; ++b) {
      const int kb = prescribed_[std::size_t(b)];
      target_E[b] = motor_target[std::size_t(joint_of_coordinate_[std::size_t(kb)])];
      delta_E[b] = target_E[b] - v_star[kb];
      for (int i = 0; i < m; ++i) J_E_(i, b) = J_(i, kb);
    }
    rhs_r.noalias() -= M_rE_ * delta_E;
    M_rr_factor_.compute(M_rr_);
    Y_ = M_rr_factor_.solve(J_r_.transpose());  // nr x m
    Eigen::VectorXd base_r = M_rr_factor_.solve(rhs_r);
    for (int a = 0; a < nr; ++a) base_r[a] += v_star[free_[std::size_t(a)]];
    schur_.noalias() = J_r_ * Y_;
    for (int i = 0; i < m; ++i) schur_(i, i) += params_.regularization;
    offset_.head(m).noalias() = J_r_ * base_r;
    offset_.head(m).noalias() += J_E_ * target_E;

    gaussSeidel(m);

    const Eigen::VectorXd v_r = base_r + Y_ * lambda_.head(m);
    Eigen::VectorXd delta_r = v_r;
    for (int a = 0; a < nr; ++a) delta_r[a] -= v_star[free_[std::size_t(a)]];
    const Eigen::VectorXd lambda_E =
        M_rE_.transpose() * delta_r + M_EE(delta_E) - J_E_.transpose() * lambda_.head(m);

    // The active set changes: a saturated motor whose joint now runs past its target pushes the
    // wrong way (it was pinned while other motors were still exact) and is let go; a motor that
    // needs more than its torque is pinned at it.
    bool newly_saturated = false;
    if (pass + 1 < kSaturationPasses)
      for (int a = 0; a < nr; ++a) {
        const int joint = joint_of_coordinate_[std::size_t(free_[std::size_t(a)])];
        if (joint < 0 || !saturated[std::size_t(joint)]) continue;
        const double lag = motor_target[std::size_t(joint)] - v_r[a];
        if (lag * std::copysign(1.0, fixed_impulse[std::size_t(joint)]) >= -kActiveSetTolerance_rad_s) continue;
        saturated[std::size_t(joint)] = false;
        fixed_impulse[std::size_t(joint)] = 0;
        newly_saturated = true;
      }
    if (pass + 1 < kSaturationPasses)
      for (int b = 0; b < ne; ++b) {
        if (std::abs(lambda_E[b]) <= motor_impulse) continue;
        const std::size_t j = std::size_t(joint_of_coordinate_[std::size_t(prescribed_[std::size_t(b)])]);
        saturated[j] = true;
        fixed_impulse[j] = std::copysign(motor_impulse, lambda_E[b]);
        newly_saturated = true;
      }
    if (!newly_saturated) {
      for (int a = 0; a < nr; ++a) v_[free_[std::size_t(a)]] = v_r[a];
      for (int b = 0; b < ne; ++b) v_[prescribed_[std::size_t(b)]] = target_E[b];
      break;
    }
  }
  std::fill(warm_.begin(), warm_.end(), 0.0);
  for (int i = 0; i < m; ++i) warm_[static_cast<std::size_t>(rows_[static_cast<std::size_t>(i)].cache)] = lambda_[i];
}

// M_EE times a vector over the prescribed coordinates.
Eigen::VectorXd VelocityStepper::M_EE(const Eigen::VectorXd& x) const {
  const int ne = static_cast<int>(prescribed_.size());
  Eigen::VectorXd out = Eigen::VectorXd::Zero(ne);
  for (int a = 0; a < ne; ++a)
    for (int b = 0; b < ne; ++b) out[a] += M_(prescribed_[std::size_t(a)], prescribed_[std::size_t(b)]) * x[b];
  return out;
}

// One-sided rows +u >= (lo - q)/h near the lower stop, -u >= (q - hi)/h near the upper one.
int VelocityStepper::addStopRows(std::size_t joint, int m, double h) {
  const double angle = state_.getQ()[nao_.joint_q[joint]];
  const double lo = jointMin_rad(joint), hi = jointMax_rad(joint);
  const int uj = int(nao_.joint_u[joint]);
  for (const auto& [gap, sign, side] : {std::tuple{angle - lo, 1.0, 0}, std::tuple{hi - angle, -1.0, 1}}) {
    if (gap > kLimitMargin_rad || m >= kMaxRows) continue;
    J_.row(m).setZero();
    J_(m, uj) = sign;
    const double target = gap > 0 ? -gap / h : -params_.penetration_recovery * gap / h;
    rows_.push_back({target, -1, 0, 0, kLimitSlot + 2 * int(joint) + side});
    lambda_[m] = warm_[std::size_t(rows_.back().cache)];
    ++m;
  }
  return m;
}

// Projected Gauss-Seidel on S lambda + offset (>= target for normals, friction in its cone).
void VelocityStepper::gaussSeidel(int m) {
  auto S = schur_.topLeftCorner(m, m);
  auto lambda = lambda_.head(m);
  for (int i = 0; i < m; ++i) {  // warm start, clamped to this step's cone
    const Row& row = rows_[std::size_t(i)];
    if (row.normal_row < 0) lambda[i] = std::max(0.0, lambda[i]);
  }
  for (int i = 0; i < m; ++i) {
    const Row& row = rows_[std::size_t(i)];
    if (row.normal_row >= 0) {
      const double bound = row.friction * lambda[row.normal_row];
      lambda[i] = std::clamp(lambda[i], -bound, bound);
    }
  }
  auto w = w_.head(m);
  w.noalias() = S * lambda;
  w += offset_.head(m);
  for (int sweep = 0; sweep < params_.iterations; ++sweep) {
    for (int i = 0; i < m; ++i) {
      const Row& row = rows_[std::size_t(i)];
      double lo = 0, hi = Infinity;
      if (row.normal_row >= 0) {
        hi = row.friction * lambda[row.normal_row];
        lo = -hi;
      }
      const double updated =
          std::clamp(lambda[i] + (row.target - w[i] - row.compliance * lambda[i]) / (S(i, i) + row.compliance), lo, hi);
      const double change = updated - lambda[i];
      if (change == 0) continue;
      lambda[i] = updated;
      w.noalias() += S.col(i) * change;
    }
  }
}

void VelocityStepper::measureFeet(double h) {
  FootForceSum feet;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const Contact& contact = contacts_[c];
    const int row = contact_first_row_[c];
    if (contact.foot < 0 || row < 0 || lambda_[row] <= 0) continue;
    Vec3 t1, t2;
    tangents(contact.normal, t1, t2);
    feet.add(contact.foot, contact.point_m,
             (contact.normal * lambda_[row] + t1 * lambda_[row + 1] + t2 * lambda_[row + 2]) / h);
  }
  feet.write(nao_, state_, readings_.left_foot, readings_.right_foot);
}

}  // namespace skillforge::simbody
