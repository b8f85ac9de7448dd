#include "foot_pressure.hpp"

#include <algorithm>

namespace skillforge::simbody {
using namespace SimTK;
using SimTK::Vec3;  // not skillforge::Vec3, the SDK's plain struct

void FootForceSum::add(int foot, const Vec3& point_m, const Vec3& force_n) {
  const double vertical = std::max(0.0, force_n[2]);
  force_[foot] += force_n;
  weighted_point_[foot] += point_m * vertical;
  weight_[foot] += vertical;
}

void FootForceSum::write(const NaoSystem& nao, const State& state, FootPressure& left, FootPressure& right) const {
  FootPressure* feet[2] = {&left, &right};
  const std::size_t foot_body[2] = {bodyOfJoint(*jointIndex("llj6")), bodyOfJoint(*jointIndex("rlj6"))};
  for (int f = 0; f < 2; ++f) {
    *feet[f] = FootPressure{};
    if (weight_[f] <= 0) continue;
    const Transform& X = nao.bodies[foot_body[f]].getBodyTransform(state);
    feet[f]->in_contact = true;
    feet[f]->point_m = fromSimTK(~X * (weighted_point_[f] / weight_[f]));
    feet[f]->force_n = fromSimTK(~X.R() * force_[f]);
  }
}

}  // namespace skillforge::simbody
