#include "contact_detection.hpp"

#include <algorithm>
#include <cmath>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

namespace {

constexpr int kBallGroundId = 250;
int robotGroundId(std::size_t body, int corner) { return static_cast<int>(body) * 9 + corner; }  // < 207
int ballRobotId(std::size_t body) { return 210 + static_cast<int>(body); }                      // < 233

// The point of a box (centre X, full size) nearest to p, and the outward normal there.
// For p inside, the nearest face.
void sphereBox(const Transform& X, const V3& size, const Vec3& centre, double radius, Vec3& point, Vec3& normal,
               double& gap) {
  const Vec3 local = ~X * centre;
  const Vec3 half(size.x / 2, size.y / 2, size.z / 2);
  Vec3 nearest;
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    nearest[k] = std::clamp(local[k], -half[k], half[k]);
    if (nearest[k] != local[k]) inside = false;
  }
  Vec3 local_normal;
  double distance;
  if (!inside) {
    const Vec3 d = local - nearest;
    distance = d.norm();
    local_normal = d / distance;
  } else {  // the face the centre is nearest to
    int axis = 0;
    double best = Infinity;
    for (int k = 0; k < 3; ++k) {
      const double depth = half[k] - std::abs(local[k]);
      if (depth < best) best = depth, axis = k;
    }
    local_normal = Vec3(0);
    local_normal[axis] = local[axis] >= 0 ? 1 : -1;
    nearest[axis] = local_normal[axis] * half[axis];
    distance = -best;
  }
  point = X * nearest;
  normal = X.R() * local_normal;
  gap = distance - radius;

}

}  // namespace

void detectContacts(const NaoSystem& nao, const State& state, const ContactMargins& margins,
                    std::vector<Contact>& out) {
  out.clear();
  const auto& model = naoBodies();
  const MobilizedBodyIndex ground = nao.matter.getGround().getMobilizedBodyIndex();
  const MobilizedBodyIndex ball_index = nao.ball.getMobilizedBodyIndex();
  const Vec3 ball_centre = nao.ball.getBodyOriginLocation(state);
  const std::size_t left_foot = 0, right_foot = 1;

  for (std::size_t i = 0; i < model.size(); ++i) {
    const NaoBody& body = model[i];
    if (body.shape == Shape::None) continue;
    const Transform& X = nao.bodies[i].getBodyTransform(state);
    const MobilizedBodyIndex index = nao.bodies[i].getMobilizedBodyIndex();
    const int foot = body.name == "lfoot" ? int(left_foot) : body.name == "rfoot" ? int(right_foot) : -1;

    // Against the floor: a box by its corners, a sphere by its lowest point.
    if (body.shape == Shape::Box) {
      const auto corners = boxCorners(body.box_size_m);
      for (int k = 0; k < 8; ++k) {
        const Vec3 p = X * corners[k];
        if (p[2] > margins.robot_ground_m) continue;
        out.push_back({robotGroundId(i, k), ContactKind::RobotGround, index, ground, Vec3(p[0], p[1], 0),
                       Vec3(0, 0, 1), p[2], foot});
      }
    } else {
      const double z = X.p()[2] - body.sphere_radius_m;
      if (z <= margins.robot_ground_m)
        out.push_back({robotGroundId(i, 8), ContactKind::RobotGround, index, ground,
                       Vec3(X.p()[0], X.p()[1], 0), Vec3(0, 0, 1), z, -1});
    }

    // Against the ball: first a cheap bounding-sphere test.
    const double reach = body.shape == Shape::Box
                             ? 0.5 * std::sqrt(body.box_size_m.x * body.box_size_m.x +
                                               body.box_size_m.y * body.box_size_m.y +
                                               body.box_size_m.z * body.box_size_m.z)
                             : body.sphere_radius_m;
    const Vec3 to_ball = ball_centre - X.p();
    if (to_ball.norm() > reach + kBallRadius_m + margins.ball_m) continue;
    Vec3 point, normal;
    double gap;
    if (body.shape == Shape::Box) {
      sphereBox(X, body.box_size_m, ball_centre, kBallRadius_m, point, normal, gap);
    } else {
      const double distance = to_ball.norm();
      normal = distance > 0 ? to_ball / distance : Vec3(0, 0, 1);
      point = X.p() + normal * body.sphere_radius_m;
      gap = distance - body.sphere_radius_m - kBallRadius_m;
    }
    if (gap <= margins.ball_m)
      out.push_back({ballRobotId(i), ContactKind::BallRobot, ball_index, index, point, normal, gap, -1});
  }

  const double ball_z = ball_centre[2] - kBallRadius_m;
  if (ball_z <= margins.ball_m)
    out.push_back({kBallGroundId, ContactKind::BallGround, ball_index, ground,
                   Vec3(ball_centre[0], ball_centre[1], 0), Vec3(0, 0, 1), ball_z, -1});
}

}  // namespace skillforge::simbody
