// SimSpark's body frames and SkillForge's: SimSpark's NAO has +x to its right and +y forward,
// SkillForge's (replays, nao_model.hpp) +x forward and +y to the left, both +z up. A body's
// SimSpark axes in world coordinates give its pose in SkillForge's frame.
#pragma once

#include <skillforge/world.hpp>

namespace skillforge::nao {

// `x_axis`, `y_axis`, `z_axis`: the body's SimSpark axes in the world (a rotation's columns).
Pose poseFromSimSparkAxes(const double x_axis[3], const double y_axis[3], const double z_axis[3], const Vec3& position_m);

}  // namespace skillforge::nao
