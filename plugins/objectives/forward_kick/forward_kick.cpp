// The thesis's forward kick objective (eq. 3.3): the ball far forward and not to a side,
// quickly; 0 after a fall.
//   objective = "forward_kick";   (the thesis's objective = "forwardKick" is the same)
#include <skillforge/skillforge.hpp>

#include "thesis_fitness.hpp"

namespace {

double forwardKick(double x, double y) { return x * x * x * skillforge::objectives::bell(y); }
using ForwardKick = skillforge::objectives::SettingFreeKickObjective<forwardKick>;

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(ForwardKick, "forward_kick", "1.0.0",
                            "The thesis's forward kick (eq. 3.3): forward distance cubed, on target, per second")
