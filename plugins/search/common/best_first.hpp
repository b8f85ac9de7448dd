// Best-first search over the SDK's SearchProblem, shared by `astar` (f = g + h) and `greedy`
// (f = h). An indexed binary heap with lazy deletion: a state reached again more cheaply is
// pushed again and its stale entry skipped when popped; states are told apart by the problem's
// key. When a limit cuts the search off, or the open list runs dry (the goal is unreachable),
// the answer is the path to the expanded state nearest the goal (lowest h), as the thesis's
// planner did (§4.3.4).
#pragma once

#include <chrono>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <skillforge/skillforge.hpp>

namespace skillforge::search {

// f = g + weight * h with UseCost (weight 1: A*; above 1: weighted A*, quicker, its plans at
// most `weight` times the cheapest's cost), f = h without.
template <bool UseCost>
SearchResult bestFirst(SearchProblem& problem, const SearchLimits& limits, double weight = 1.0) {
  struct Node {
    StateId state;
    std::int64_t parent;
    ActionId action;
    double g, h;
  };
  struct Entry {
    double f, h;
    std::size_t node;
    bool operator<(const Entry& o) const { return f != o.f ? f > o.f : (h != o.h ? h > o.h : node > o.node); }
  };
  const auto started = std::chrono::steady_clock::now();
  std::vector<Node> nodes;
  nodes.reserve(std::min<std::size_t>(limits.max_expansions * 8 + 1, 1 << 22));
  std::priority_queue<Entry> open;
  std::unordered_map<std::uint64_t, double> best_g;  // by key: the cheapest g seen
  std::unordered_set<std::uint64_t> closed;
  best_g.reserve(1 << 16);

  const StateId start = problem.initial();
  nodes.push_back({start, -1, 0, 0.0, problem.heuristic(start)});
  open.push({UseCost ? weight * nodes[0].h : nodes[0].h, nodes[0].h, 0});
  best_g[problem.key(start)] = 0.0;

  SearchResult result;
  std::size_t nearest = 0, goal = SIZE_MAX;
  std::vector<Successor> successors;
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    const Node node = nodes[top.node];
    const std::uint64_t key = problem.key(node.state);
    if (closed.count(key)) continue;  // a stale entry: reached more cheaply before
    closed.insert(key);
    if (node.h < nodes[nearest].h) nearest = top.node;
    if (problem.isGoal(node.state)) {
      goal = top.node;
      break;
    }
    if (result.expansions >= limits.max_expansions) break;
    if ((result.expansions & 255) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > limits.max_time_s)
      break;
    ++result.expansions;
    successors.clear();
    problem.successors(node.state, successors);
    for (const Successor& s : successors) {
      const double g = node.g + s.cost;
      const std::uint64_t k = problem.key(s.state);
      if (closed.count(k)) continue;
      const auto seen = best_g.find(k);
      if (seen != best_g.end() && seen->second <= g) continue;
      best_g[k] = g;
      const double h = problem.heuristic(s.state);
      nodes.push_back({s.state, static_cast<std::int64_t>(top.node), s.action, g, h});
      open.push({UseCost ? g + weight * h : h, h, nodes.size() - 1});
    }
  }
  result.reached_goal = goal != SIZE_MAX;
  std::size_t at = result.reached_goal ? goal : nearest;
  result.cost = nodes[at].g;
  std::vector<std::size_t> path;
  for (std::int64_t n = static_cast<std::int64_t>(at); n >= 0; n = nodes[std::size_t(n)].parent) path.push_back(std::size_t(n));
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    result.states.push_back(nodes[*it].state);
    if (it != path.rbegin()) result.actions.push_back(nodes[*it].action);
  }
  return result;
}

}  // namespace skillforge::search
