// A planning domain (thesis §4.3.2, listing 4.1): the behaviours a plan is made of, each with
// the behaviours that may precede it, the preconditions it needs, its duration and its effect
// on the agent's pose and the ball, in the agent's frame.
//   ActionsDescription = (
//     /* (ActionName, PreviousActions, Preconditions, Time, DeltaX, DeltaY, DeltaT,
//         DeltaBallX = 0, DeltaBallY = 0) */
//     ("Front", [], [], 1.08, 0.1, 0.0, 0.0),
//     ("FrontF", ["Front", "FrontF"], ["AlignedWBall"], 1.79, 0.28, 0.0, 0.0)
//   );
// Time in s, DeltaX/DeltaY/DeltaBall in m (x forward, y left of the agent), DeltaT in degrees.
// For executing plans (`skillforge plan --execute`, `skillforge calibrate`), each action may name
// the behaviour file that performs it, relative to the domain file:
//   Behaviours = { Front = "../behaviors/walk/Front.xml"; FrontF = "../behaviors/walk/FrontF.xml"; };
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace skillforge::kernel {

enum class Precondition {
  HasTheBall,    // the ball within 0.3 m of the agent and within 30 degrees of its heading
  AlignedWBall,  // the ball within 10 degrees of the agent's heading
};

const char* preconditionNames();  // "AlignedWBall, HasTheBall"

struct PlanAction {
  std::string name;
  std::vector<std::size_t> previous;  // indices of the actions that may precede; empty = any
  std::vector<Precondition> preconditions;
  double time_s = 0;
  double dx_m = 0, dy_m = 0, dtheta_deg = 0;
  double ball_dx_m = 0, ball_dy_m = 0;
  std::filesystem::path behaviour;  // the behaviour file that performs it (empty: none given)
};

struct PlanningDomain {
  std::filesystem::path file;
  std::vector<PlanAction> actions;

  // Throws InputError with file:line: a malformed entry, an unknown previous action or
  // precondition (listing the known ones), a non-finite or non-positive time, a behaviour for
  // an action the domain does not have.
  static PlanningDomain read(const std::filesystem::path& file);
  std::size_t index(const std::string& name) const;  // SIZE_MAX if none
};

}  // namespace skillforge::kernel
