// Contact forces on the feet, summed as SimSpark's foot pressure perceptors report them: the
// total force and its centre (weighted by the vertical force), in each foot's frame. Both
// contact models feed it.
#pragma once

#include <Simbody.h>
#include <skillforge/world.hpp>

#include "nao_system.hpp"

namespace skillforge::simbody {

class FootForceSum {
 public:
  // A contact force on foot 0 (left) or 1 (right), at a point, both in the ground frame.
  void add(int foot, const SimTK::Vec3& point_m, const SimTK::Vec3& force_n);
  // Needs the state realized to Position.
  void write(const NaoSystem& nao, const SimTK::State& state, FootPressure& left, FootPressure& right) const;

 private:
  SimTK::Vec3 force_[2] = {SimTK::Vec3(0), SimTK::Vec3(0)};
  SimTK::Vec3 weighted_point_[2] = {SimTK::Vec3(0), SimTK::Vec3(0)};
  double weight_[2] = {0, 0};
};

}  // namespace skillforge::simbody
