#include "compliant_stepper.hpp"

#include <algorithm>
#include <cmath>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

class CompliantStepper::Servos final : public Force::Custom::Implementation {
 public:
  Servos(const NaoSystem& nao, double torque_limit, double linear_drag, double angular_drag)
      : nao_(nao), torque_limit_(torque_limit), linear_drag_(linear_drag), angular_drag_(angular_drag) {}

  // Gains from each joint's own inertia at the zero pose: stiff, yet stable for this step.
  void setGains(const State& state, double step_s) {
    Matrix M;
    nao_.matter.calcM(state, M);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const double inertia = M(nao_.joint_u[j], nao_.joint_u[j]);
      kd_[j] = 0.5 * inertia / step_s;
      kp_[j] = 0.1 * inertia / (step_s * step_s);
    }
  }

  // A new cycle: each joint tracks its angle now plus the commanded speed times the time since.
  void startCycle(const State& state, const JointVelocities& command) {
    start_s_ = state.getTime();
    command_ = command;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const double angle = state.getQ()[nao_.joint_q[j]];
      // Like a velocity motor, a saturated joint loses its position instead of winding up.
      const double window = torque_limit_ / kp_[j];
      reference_[j] = held_ ? std::clamp(reference_[j], angle - window, angle + window) : angle;
    }
    held_ = true;
  }
  void endCycle(double cycle_s) {
    for (std::size_t j = 0; j < kJointCount; ++j) reference_[j] += command_[j] * cycle_s;
  }
  void release() { held_ = false; }

  void calcForce(const State& state, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&,
                 Vector& mobility_forces) const override {
    const double since = state.getTime() - start_s_;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const double angle = state.getQ()[nao_.joint_q[j]], speed = state.getU()[nao_.joint_u[j]];
      const double torque = kp_[j] * (reference_[j] + command_[j] * since - angle) + kd_[j] * (command_[j] - speed);
      mobility_forces[nao_.joint_u[j]] += std::clamp(torque, -torque_limit_, torque_limit_);
    }
    const MobilizedBodyIndex ball = nao_.ball.getMobilizedBodyIndex();
    body_forces[ball] += SpatialVec(-angular_drag_ * nao_.ball.getBodyAngularVelocity(state),
                                    -linear_drag_ * nao_.ball.getBodyOriginVelocity(state));
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  const NaoSystem& nao_;
  double torque_limit_, linear_drag_, angular_drag_;
  std::array<double, kJointCount> kp_{}, kd_{}, reference_{};
  JointVelocities command_{};
  double start_s_ = 0;
  bool held_ = false;
};

CompliantStepper::CompliantStepper(const CompliantStepperParams& params)
    : params_(params), tracker_(nao_.system), contact_(nao_.system, tracker_) {
  // Friction below this slip speed is viscous, mu N / vt: at 0.01 m/s (the default) it is too
  // stiff for an explicit 1 ms step on a 0.2 kg foot.
  contact_.setTransitionVelocity(0.1);
  const auto& model = naoBodies();
  // Brick-halfspace reads the stiffness per corner in N/m (k = E/2); Hertz pairs read it in Pa.
  const ContactMaterial floor(1e5, 0.5, params.ground_friction, params.ground_friction, 0);
  const ContactMaterial robot_brick(1e5, 1.0, params.ground_friction * 1.5, params.ground_friction, 0);
  const ContactMaterial robot_round(2e6, 0.5, 0.5, 0.5, 0);
  const double ball_dissipation = 1.0 - params.ball_restitution;  // Hunt-Crossley c, s/m (rough)
  const ContactMaterial ball_material(2e6, ball_dissipation, 1.0, 1.0, 0);

  const ContactCliqueId robot = ContactSurface::createNewContactClique();
  const ContactCliqueId floor_exempt = ContactSurface::createNewContactClique();
  nao_.matter.Ground().updBody().addContactSurface(
      Transform(Rotation(Pi / 2, YAxis)),  // the half-space x > 0 turned to z < 0
      ContactSurface(ContactGeometry::HalfSpace(), floor).joinClique(floor_exempt));
  for (std::size_t i = 0; i < model.size(); ++i) {
    const NaoBody& body = model[i];
    Body& b = nao_.bodies[i].updBody();
    if (body.shape == Shape::Sphere) {
      b.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(body.sphere_radius_m), robot_round)
                                           .joinClique(robot));
    } else if (body.shape == Shape::Box) {
      const Vec3 half(body.box_size_m.x / 2, body.box_size_m.y / 2, body.box_size_m.z / 2);
      b.addContactSurface(Transform(), ContactSurface(ContactGeometry::Brick(half), robot_brick).joinClique(robot));
      if (body.name == "lfoot" || body.name == "rfoot" || body.name == "lshank" || body.name == "rshank")
        b.addContactSurface(Transform(), ContactSurface(ContactGeometry::Ellipsoid(half), robot_round)
                                             .joinClique(robot)
                                             .joinClique(floor_exempt));
    }
  }
  nao_.ball.updBody().addContactSurface(Transform(),
                                        ContactSurface(ContactGeometry::Sphere(kBallRadius_m), ball_material));

  servos_ = new Servos(nao_, params.motor_torque_limit_Nm, params.ball_linear_drag, params.ball_angular_drag);
  Force::Custom(nao_.forces, servos_);  // the force subsystem owns it
  nao_.finish();
  nao_.system.realize(nao_.defaultState(), Stage::Position);
  servos_->setGains(nao_.defaultState(), params.step_s);
  foot_surface_[0] = tracker_.getContactSurfaceIndex(nao_.bodies[bodyOfJoint(*jointIndex("llj6"))], 0);
  foot_surface_[1] = tracker_.getContactSurfaceIndex(nao_.bodies[bodyOfJoint(*jointIndex("rlj6"))], 0);
  integrator_ = std::make_unique<SemiExplicitEulerIntegrator>(nao_.system, params.step_s);
  state_ = nao_.defaultState();
  changed();
}

CompliantStepper::~CompliantStepper() = default;

void CompliantStepper::changed() {
  servos_->release();
  readings_ = CycleReadings{};
}

void CompliantStepper::cycle(const JointVelocities& command, double cycle_s) {
  nao_.system.realize(state_, Stage::Velocity);
  const Vec3 torso_velocity_before = nao_.bodies[0].getBodyOriginVelocity(state_);
  servos_->startCycle(state_, command);
  integrator_->initialize(state_);
  const double end = state_.getTime() + cycle_s;
  while (integrator_->getTime() < end - 1e-12) {
    integrator_->setFinalTime(end);
    const auto status = integrator_->stepTo(end, end);
    if (status == Integrator::EndOfSimulation) break;
  }
  state_ = integrator_->getState();
  servos_->endCycle(cycle_s);
  nao_.system.realize(state_, Stage::Acceleration);
  readings_.torso_acceleration_m_s2 = (nao_.bodies[0].getBodyOriginVelocity(state_) - torso_velocity_before) / cycle_s;
  measureFeet();
}

void CompliantStepper::measureFeet() {
  FootPressure* feet[2] = {&readings_.left_foot, &readings_.right_foot};
  Vec3 force[2] = {Vec3(0), Vec3(0)}, moment_point[2] = {Vec3(0), Vec3(0)};
  double normal_sum[2] = {0, 0};
  const ContactSnapshot& contacts = tracker_.getActiveContacts(state_);
  for (int k = 0; k < contact_.getNumContactForces(state_); ++k) {
    const ContactForce& cf = contact_.getContactForce(state_, k);
    const Contact& c = contacts.getContactById(cf.getContactId());
    if (c.isEmpty()) continue;
    for (int f = 0; f < 2; ++f) {
      const double sign = c.getSurface2() == foot_surface_[f] ? 1 : c.getSurface1() == foot_surface_[f] ? -1 : 0;
      if (sign == 0) continue;
      const Vec3 on_foot = sign * cf.getForceOnSurface2()[1];
      force[f] += on_foot;
      moment_point[f] += cf.getContactPoint() * std::max(0.0, on_foot[2]);
      normal_sum[f] += std::max(0.0, on_foot[2]);
    }
  }
  const std::size_t foot_body[2] = {bodyOfJoint(*jointIndex("llj6")), bodyOfJoint(*jointIndex("rlj6"))};
  for (int f = 0; f < 2; ++f) {
    *feet[f] = FootPressure{};
    if (normal_sum[f] <= 0) continue;
    const Transform& X = nao_.bodies[foot_body[f]].getBodyTransform(state_);
    feet[f]->in_contact = true;
    feet[f]->point_m = fromSimTK(~X * (moment_point[f] / normal_sum[f]));
    feet[f]->force_n = fromSimTK(~X.R() * force[f]);
  }
}

}  // namespace skillforge::simbody
