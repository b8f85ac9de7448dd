#include "compliant_contact.hpp"

#include <algorithm>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

namespace {
const char* const kFootNames[2] = {"lfoot", "rfoot"};
}

CompliantContact::CompliantContact(NaoSystem& nao, const CompliantContactParams& params)
    : nao_(nao), tracker_(nao.system), contact_(nao.system, tracker_) {
  // Friction below this slip speed is viscous (mu N / vt): Simbody's default 0.01 m/s is too
  // stiff for an explicit step on a 0.2 kg foot.
  contact_.setTransitionVelocity(0.01);
  // Brick-halfspace reads the stiffness per corner in N/m (k = E/2); Hertz pairs read it in Pa.
  const ContactMaterial floor(1e5, 1.0, params.ground_friction * 1.5, params.ground_friction, 0);
  const ContactMaterial robot_brick(1e5, 1.0, params.ground_friction * 1.5, params.ground_friction, 0);
  const ContactMaterial robot_round(2e6, 0.5, 0.5, 0.5, 0);
  const double ball_dissipation = 1.0 - params.ball_restitution;  // Hunt-Crossley c, s/m (rough)
  const ContactMaterial ball_material(2e6, ball_dissipation, 1.0, 1.0, 0);

  const ContactCliqueId robot = ContactSurface::createNewContactClique();
  const ContactCliqueId floor_exempt = ContactSurface::createNewContactClique();
  nao.matter.Ground().updBody().addContactSurface(
      Transform(Rotation(Pi / 2, YAxis)),  // the half-space x > 0 turned to z < 0
      ContactSurface(ContactGeometry::HalfSpace(), floor).joinClique(floor_exempt));
  const auto& model = naoBodies();
  for (std::size_t i = 0; i < model.size(); ++i) {
    const NaoBody& body = model[i];
    Body& b = nao.bodies[i].updBody();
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
  nao.ball.updBody().addContactSurface(Transform(),
                                       ContactSurface(ContactGeometry::Sphere(kBallRadius_m), ball_material));
}

void CompliantContact::finish() {
  const auto& model = naoBodies();
  for (int f = 0; f < 2; ++f)
    for (std::size_t i = 0; i < model.size(); ++i)
      if (model[i].name == kFootNames[f]) foot_surface_[f] = tracker_.getContactSurfaceIndex(nao_.bodies[i], 0);
}

void CompliantContact::measureFeet(const State& state, FootPressure& left, FootPressure& right) const {
  FootPressure* feet[2] = {&left, &right};
  Vec3 force[2] = {Vec3(0), Vec3(0)}, moment_point[2] = {Vec3(0), Vec3(0)};
  double normal_sum[2] = {0, 0};
  const ContactSnapshot& contacts = tracker_.getActiveContacts(state);
  for (int k = 0; k < contact_.getNumContactForces(state); ++k) {
    const ContactForce& cf = contact_.getContactForce(state, k);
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
  const auto& model = naoBodies();
  for (int f = 0; f < 2; ++f) {
    *feet[f] = FootPressure{};
    if (normal_sum[f] <= 0) continue;
    for (std::size_t i = 0; i < model.size(); ++i) {
      if (model[i].name != kFootNames[f]) continue;
      const Transform& X = nao_.bodies[i].getBodyTransform(state);
      feet[f]->in_contact = true;
      feet[f]->point_m = fromSimTK(~X * (moment_point[f] / normal_sum[f]));
      feet[f]->force_n = fromSimTK(~X.R() * force[f]);
    }
  }
}

}  // namespace skillforge::simbody
