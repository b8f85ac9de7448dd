// The thesis's side kick objective (eq. 3.1): the ball far to the left and not forward nor
// back, quickly; 0 after a fall.
//   objective = "side_kick";   (the thesis's objective = "sideKick" is the same)
#include <skillforge/skillforge.hpp>

#include "thesis_fitness.hpp"

namespace {

double sideKick(double x, double y) { return y * y * y * skillforge::objectives::bell(x); }
using SideKick = skillforge::objectives::SettingFreeKickObjective<sideKick>;

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(SideKick, "side_kick", "1.0.0",
                            "The thesis's side kick (eq. 3.1): lateral distance cubed, on target, per second")
