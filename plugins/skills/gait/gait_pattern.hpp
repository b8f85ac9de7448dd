// A walking gait as foot trajectories: one cycle is two steps (the leading leg, then the other),
// each step a double-support shift of the weight, a swing of one foot along a lifted arc and a
// double-support landing, with the torso swaying over the standing foot. A behaviour of N cycles
// starts from wherever the feet are (the last pose of whatever ran before), so walks, side steps
// and turns chain in any order.
//   forward:  every step puts the swinging foot stepX ahead of its hip and the other stepX behind
//             (continuous walking: the body advances 2 * stepX per step once under way);
//   sideways: the leading leg (on the side of the motion) opens by stepY, the other closes;
//   turning:  the leading leg (on the side of the turn: only toe-out yaw is possible) opens by turn, the
//             other closes.
#pragma once

#include <vector>

#include "leg_kinematics.hpp"

namespace skillforge::gait {

struct GaitParameters {
  double step_time_s = 0.25;     // one step, half a cycle
  double step_x_m = 0.02;        // each foot's forward offset from its hip at landing (+-)
  double step_y_m = 0;           // sideways per cycle (+: left)
  double turn_deg = 0;           // per cycle (+: counter-clockwise)
  double step_height_m = 0.02;   // the swinging foot's lift
  double sway_m = 0.02;          // the torso's sideways shift over the standing foot
  double hip_height_m = 0.19;    // the ankles' depth below the hips
  double lean_deg = 0;           // the torso's forward pitch
  double double_support = 0.2;   // the fraction of a step on both feet
  double foot_spread_m = 0;      // each foot's sideways offset from below its hip (+: outward)
  int cycles = 1;
};

struct FeetPlacement {
  FootPlacement left, right;
};

class GaitPattern {
 public:
  GaitPattern(const GaitParameters& p, const FeetPlacement& start);
  double duration_s() const { return 2.0 * parameters_.cycles * parameters_.step_time_s; }
  // Where the feet are t seconds after the start (held at the end after duration_s()).
  FeetPlacement at(double t_s) const;
  // Whether the left leg swings first in every cycle.
  bool leftLeads() const { return left_leads_; }

 private:
  struct Step {
    bool left_swings;
    FeetPlacement from, to;
  };
  FeetPlacement target(int step_in_cycle, bool left_swings) const;

  GaitParameters parameters_;
  bool left_leads_;
  std::vector<Step> steps_;
};

}  // namespace skillforge::gait
