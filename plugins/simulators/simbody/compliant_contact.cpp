#include "compliant_contact.hpp"

#include "foot_pressure.hpp"

#include <algorithm>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct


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
  const char* const ankle_roll[2] = {"llj6", "rlj6"};  // what moves each foot
  for (int f = 0; f < 2; ++f)
    foot_surface_[f] = tracker_.getContactSurfaceIndex(nao_.bodies[bodyOfJoint(*jointIndex(ankle_roll[f]))], 0);
}

void CompliantContact::measureFeet(const State& state, FootPressure& left, FootPressure& right) const {
  FootForceSum feet;
  const ContactSnapshot& contacts = tracker_.getActiveContacts(state);
  for (int k = 0; k < contact_.getNumContactForces(state); ++k) {
    const ContactForce& cf = contact_.getContactForce(state, k);
    const Contact& c = contacts.getContactById(cf.getContactId());
    if (c.isEmpty()) continue;
    for (int f = 0; f < 2; ++f) {
      const double sign = c.getSurface2() == foot_surface_[f] ? 1 : c.getSurface1() == foot_surface_[f] ? -1 : 0;
      if (sign != 0) feet.add(f, cf.getContactPoint(), sign * cf.getForceOnSurface2()[1]);
    }
  }
  feet.write(nao_, state, left, right);
}

}  // namespace skillforge::simbody
