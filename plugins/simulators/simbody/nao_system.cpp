#include "nao_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

namespace {

MassProperties massProperties(const NaoBody& body) {
  const UnitInertia gyration =
      body.shape == Shape::Box
          ? UnitInertia::brick(body.box_size_m.x / 2, body.box_size_m.y / 2, body.box_size_m.z / 2)
          : UnitInertia::sphere(body.sphere_radius_m);
  return MassProperties(body.mass_kg, Vec3(0), gyration);  // body origin = its centre of mass
}

}  // namespace

std::array<Vec3, 8> boxCorners(const V3& size) {
  std::array<Vec3, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[k] = Vec3((k & 1 ? 0.5 : -0.5) * size.x, (k & 2 ? 0.5 : -0.5) * size.y, (k & 4 ? 0.5 : -0.5) * size.z);
  return corners;
}

NaoSystem::NaoSystem() : matter(system), forces(system) {
  Force::Gravity(forces, matter, -ZAxis, kGravity_m_s2);
  const auto& model = naoBodies();
  bodies.reserve(model.size());
  for (const NaoBody& body : model) {
    Body::Rigid rigid(massProperties(body));
    if (body.parent < 0) {
      bodies.push_back(MobilizedBody::Free(matter.Ground(), Transform(), rigid, Transform()));
      continue;
    }
    const NaoBody& parent = model[static_cast<std::size_t>(body.parent)];
    // Simbody's pin turns about the z axis of its frames: point z along the hinge axis.
    const Rotation hinge(UnitVec3(toSimTK(body.axis)), ZAxis);
    const Vec3 anchor = toSimTK(body.anchor_m);
    bodies.push_back(MobilizedBody::Pin(bodies[static_cast<std::size_t>(body.parent)],
                                        Transform(hinge, anchor - toSimTK(parent.centre_m)), rigid,
                                        Transform(hinge, anchor - toSimTK(body.centre_m))));
    joint_body[*body.joint] = bodies.back().getMobilizedBodyIndex();
  }
  left_foot_ = bodyNamed("lfoot");
  right_foot_ = bodyNamed("rfoot");
  ball = MobilizedBody::Free(matter.Ground(), Transform(),
                             Body::Rigid(MassProperties(kBallMass_kg, Vec3(0), UnitInertia::sphere(kBallRadius_m))),
                             Transform());
}

void NaoSystem::finish() {
  default_state_ = system.realizeTopology();
  system.realizeModel(default_state_);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const MobilizedBody& body = matter.getMobilizedBody(joint_body[j]);
    joint_q[j] = body.getFirstQIndex(default_state_);
    joint_u[j] = body.getFirstUIndex(default_state_);
  }
  system.realize(default_state_, Stage::Position);
  beam(default_state_, 0, 0, 0, 0.0);
  placeBall(default_state_, {1, 0, kBallRadius_m}, {});
  system.realize(default_state_, Stage::Velocity);
}

double NaoSystem::lowestPoint_m(const State& state) const {
  double lowest = std::numeric_limits<double>::infinity();
  const auto& model = naoBodies();
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Transform& X = bodies[i].getBodyTransform(state);
    if (model[i].shape == Shape::Box)
      for (const Vec3& corner : boxCorners(model[i].box_size_m)) lowest = std::min(lowest, (X * corner)[2]);
    if (model[i].shape == Shape::Sphere) lowest = std::min(lowest, X.p()[2] - model[i].sphere_radius_m);
  }
  return lowest;
}

void NaoSystem::beam(State& state, double x_m, double y_m, double heading_deg, double clearance_m) const {
  const MobilizedBody& torso = bodies[0];
  const Rotation upright(heading_deg * Pi / 180, ZAxis);
  torso.setQToFitTransform(state, Transform(upright, Vec3(x_m, y_m, 1.0)));
  system.realize(state, Stage::Position);
  const double drop = lowestPoint_m(state) - clearance_m;
  torso.setQToFitTransform(state, Transform(upright, Vec3(x_m, y_m, 1.0 - drop)));
  state.updU() = 0;  // the robot and the ball at rest
}

void NaoSystem::placeBall(State& state, const skillforge::Vec3& position_m,
                          const skillforge::Vec3& velocity_m_s) const {
  ball.setQToFitTransform(state, Transform(Vec3(position_m.x, position_m.y, position_m.z)));
  ball.setUToFitVelocity(state, SpatialVec(Vec3(0), Vec3(velocity_m_s.x, velocity_m_s.y, velocity_m_s.z)));
}

JointAngles NaoSystem::jointAngles_deg(const State& state) const {
  JointAngles angles{};
  for (std::size_t j = 0; j < kJointCount; ++j) angles[j] = state.getQ()[joint_q[j]] * 180 / Pi;
  return angles;
}

GroundTruth NaoSystem::groundTruth(const State& state) const {
  GroundTruth truth;
  const Transform& X = bodies[0].getBodyTransform(state);
  truth.torso_position_m = fromSimTK(X.p());
  const Vec3 forward = X.R() * Vec3(1, 0, 0);
  truth.torso_heading_deg = std::atan2(forward[1], forward[0]) * 180 / Pi;
  truth.torso_up = fromSimTK(X.R() * Vec3(0, 0, 1));
  truth.ball_position_m = fromSimTK(ball.getBodyOriginLocation(state));
  truth.ball_velocity_m_s = fromSimTK(ball.getBodyOriginVelocity(state));
  truth.left_foot_m = fromSimTK(bodies[left_foot_].getBodyOriginLocation(state));
  truth.right_foot_m = fromSimTK(bodies[right_foot_].getBodyOriginLocation(state));
  truth.fallen = truth.torso_up.z < 0.6 || truth.torso_position_m.z < 0.25;
  return truth;
}

std::vector<BodyModel> NaoSystem::bodyModels() const { return naoBodyModels(); }

std::vector<Pose> NaoSystem::bodyPoses(const State& state) const {
  std::vector<Pose> poses;
  for (const auto& body : bodies) {
    const Transform& X = body.getBodyTransform(state);
    const SimTK::Quaternion q = X.R().convertRotationToQuaternion();
    poses.push_back({fromSimTK(X.p()), q[0], q[1], q[2], q[3]});
  }
  return poses;
}

}  // namespace skillforge::simbody
