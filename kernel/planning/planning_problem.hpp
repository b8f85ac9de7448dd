// The planning engine (thesis ch. 4): a state is the agent's pose (x, y, heading) and the ball,
// in field coordinates; an action's effect applies in the agent's frame. Costs and heuristics
// are normalized as the thesis does (eq. 4.2-4.6) and obstacles penalize the states near them
// (eq. 4.7-4.8). It is an SDK SearchProblem, so any search plugin solves it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planning/plan_lattice_table.hpp"
#include "planning/planning_domain.hpp"
#include "skillforge/large_pages.hpp"
#include "skillforge/search.hpp"

namespace skillforge::kernel {

struct PlanPose {
  double x_m = 0, y_m = 0, theta_deg = 0;
};

struct PlanPoint {
  double x_m = 0, y_m = 0;
};

enum class PlanHeuristic {
  Time,    // a lower bound of the time still needed, walking and turning (where the agent
           // must face to walk fast): never overestimates, so A* plans are the cheapest
  Thesis,  // eq. 4.5 + 4.6, the orientation weighing more near the goal: quicker, not optimal
};

struct PlanningSpec {
  PlanPose start;
  std::optional<std::size_t> start_previous;  // the action the agent is in the middle of
  PlanPoint ball;
  PlanPose goal;
  double position_tolerance_m = 0.2, orientation_tolerance_deg = 15;
  double adaptive_fraction = 0;  // > 0: position tolerance >= this x the start's distance (§4.3.6)
  std::optional<PlanPoint> ball_goal;
  double ball_tolerance_m = 0.2;
  std::vector<PlanPoint> obstacles;
  double obstacle_radius_m = 1.0, obstacle_weight = 1.0;
  // No state, and no straight segment between two states, comes nearer an obstacle than this
  // (0: none). A start already nearer may only move away.
  double obstacle_clearance_m = 0;
  // Seconds added to an action that differs from the one before it: a change of walk is where
  // walks fall (on the server's twin 2% of the changes fell, 0.5% of the repeats), so a plan
  // may pay a little time for fewer of them. Never lowers a cost, so A*'s plans stay the cheapest.
  double switch_cost_s = 0;
  // With a switch cost: states dominated by another at the same key, whose last action allows
  // the same next actions, at least the switch cost cheaper, are not made (below). Tests turn
  // it off to check that it loses nothing.
  bool prune_dominated = true;
  PlanHeuristic heuristic = PlanHeuristic::Time;
  // With heuristic Time: also the lattice table's bound (plan_lattice_table.hpp), made once per
  // process for each domain, tolerance and heading offset (0.05-0.5 s each), so off by default.
  bool lattice_table = false;
  // State identity for the search: 0 = half the tolerances.
  double key_position_m = 0, key_orientation_deg = 0;
};

// The thesis's normalizations, one per equation.
double timeBetweenStates(double distance_m, double min_speed_m_s);                      // eq. 4.3
double normalizedCost(double sum_of_durations_s, double time_between_start_and_goal_s);  // eq. 4.4
double distanceHeuristic(double distance_m, double start_distance_m);                   // eq. 4.5
double orientationHeuristic(double difference_deg, double worst_deg = 180.0);           // eq. 4.6
double obstaclePenalty(double distance_m, double radius_m);                             // eq. 4.7
double obstaclesPenalty(const PlanPoint& at, const std::vector<PlanPoint>& obstacles, double radius_m);  // eq. 4.8

// The smallest difference between two headings, degrees in [0, 180].
double headingDifference(double a_deg, double b_deg);

// How near the straight segment from a to b comes to p.
double segmentDistance(const PlanPoint& a, const PlanPoint& b, const PlanPoint& p);
// The least distance of a path (poses joined by straight segments) to any obstacle; infinite
// without obstacles.
double pathClearance(const std::vector<PlanPose>& path, const std::vector<PlanPoint>& obstacles);

class PlanningProblem final : public SearchProblem {
 public:
  struct State {
    PlanPose agent;
    PlanPoint ball;
    std::int32_t last_action = -1;  // -1: none yet
    double g = 0;                   // the cost of the path that made this state
  };

  PlanningProblem(const PlanningDomain& domain, const PlanningSpec& spec);
  ~PlanningProblem() override;
  PlanningProblem(const PlanningProblem&) = delete;
  PlanningProblem& operator=(const PlanningProblem&) = delete;

  StateId initial() override;
  void successors(StateId state, std::vector<Successor>& out) override;
  double heuristic(StateId state) override;
  bool isGoal(StateId state) override;
  std::uint64_t key(StateId state) override;

  const State& state(StateId id) const { return states_[id]; }
  double positionTolerance_m() const { return position_tolerance_m_; }
  double orientationTolerance_deg() const { return spec_.orientation_tolerance_deg; }
  // The normalizer of costs: eq. 4.3 from start to goal (distance and turn).
  double referenceTime_s() const { return reference_time_s_; }
  // Whether an action may follow in this state (previous actions and preconditions).
  bool allowed(const State& s, std::size_t action) const;
  // The distance still to cover: to the ball, the ball to its goal, then to the agent's goal.
  double stagedDistance(const State& s) const;
  // The lattice table's part of the heuristic, seconds (0 without a table; tests check it).
  double latticeBound_s(const State& s) const;
  bool hasLatticeTable() const { return lattice_ != nullptr; }
  // Whether the move from `from` to `to` keeps obstacleClearance.
  bool keepsClear(const PlanPoint& from, const PlanPoint& to) const;

 private:
  // Seconds at least to walk `distance_m` towards the goal and end within the heading
  // tolerance, when walking fast means facing a certain way (below).
  double walkAndTurnTime_s(const State& s, double distance_m) const;
  // The state's cells at the key's resolution, with a class of last actions: key() uses
  // follow_class_, dominanceKey() allowed_class_ (the key without the switch cost's split).
  std::uint64_t cellKey(const State& s, std::int64_t last_class) const;
  std::uint64_t dominanceKey(const State& s) const;

  const PlanningDomain& domain_;
  PlanningSpec spec_;
  std::vector<State, LargePageAllocator<State>> states_;
  double position_tolerance_m_ = 0;
  double reference_time_s_ = 1;
  double fastest_speed_m_s_ = 0, fastest_turn_deg_s_ = 0;
  // Sector k of headings relative to the bearing to the goal, [k, k + 1) x 10 degrees from
  // -180: walking with a heading in it nears the goal at most 1 / slowness_s_m_[k] m per s.
  std::vector<double> slowness_s_m_;
  std::vector<int> sectors_by_speed_;  // the sectors one can walk in, fastest first
  bool combined_moves_ = false;  // some action both walks and turns
  // By last action (+1; 0 = none): which actions may follow it, as a class. Two states that
  // differ only in a last action of the same class have the same future: one key.
  std::vector<std::int64_t> follow_class_;
  std::vector<std::int64_t> allowed_class_;  // the same, without the switch cost's split
  std::unordered_map<std::uint64_t, double> least_g_;  // the least g made, per dominance key
  double switch_cost_ = 0;                              // in the costs' units
  double start_distance_m_ = 1;
  // The lattice's cost-to-go near the goal (heuristic Time; null when the domain has none), and
  // the goal's heading as the rotation into its frame, where the table is.
  std::shared_ptr<const LatticeTable> lattice_;
  double goal_cos_ = 1, goal_sin_ = 0;
};

}  // namespace skillforge::kernel
