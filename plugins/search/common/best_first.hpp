// Best-first search over the SDK's SearchProblem, shared by `astar` (f = g + w h), `greedy`
// (f = h) and `arastar` (weighted A* repeated with falling weights). A binary heap with lazy
// deletion: a state reached again more cheaply is pushed again and its stale entry skipped
// when popped; states are told apart by the problem's key, in one open-addressing table.
// A key closed before is opened again when it is reached more cheaply, so an inconsistent
// heuristic still gives the cheapest plan: with exact state identity A* finds the cost a
// uniform-cost search finds (tested); where a key merges nearby states, which of them stands
// for it depends on the order they come, for both searches. When a limit cuts the search off,
// or the open list runs dry (the goal is unreachable), the answer is the path to the expanded
// state nearest the goal (lowest h), as the thesis's planner did (§4.3.4).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

#include <skillforge/large_pages.hpp>
#include <skillforge/skillforge.hpp>

namespace skillforge::search {

// Per key: the cheapest g seen and whether that state was expanded. A search starts with
// reset(), which empties the table in O(1) by a new generation, so that a planner replanning
// every cycle reuses its memory instead of mapping and faulting in new pages each time.
class KeyTable {
 public:
  struct Slot {
    std::uint64_t key;
    double g;
    std::uint32_t generation;  // the slot is used when it is the table's
    bool closed;
  };
  KeyTable() : slots_(1 << 12, Slot{0, 0, 0, false}) {}
  void reset() {
    size_ = 0;
    if (++generation_ == 0) {  // wrapped: forget every slot once
      for (Slot& s : slots_) s.generation = 0;
      generation_ = 1;
    }
  }
  // The slot of `key`, made (unused g = infinity) if new.
  Slot& at(std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& s = find(slots_, key, generation_);
    if (s.generation != generation_) s = {key, std::numeric_limits<double>::infinity(), generation_, false}, ++size_;
    return s;
  }
  // Asks the memory for `key`'s home slot ahead of at(): a search looks up all of a state's
  // successors, and their slots are scattered over a table larger than the caches, so fetching
  // them together instead of one miss after another is most of a lookup's time saved.
  void prefetch(std::uint64_t key) const { __builtin_prefetch(&slots_[home(key, slots_.size() - 1)]); }

 private:
  using Slots = std::vector<Slot, LargePageAllocator<Slot>>;
  static std::size_t home(std::uint64_t key, std::size_t mask) { return (key * 0x9E3779B97F4A7C15ULL) >> 20 & mask; }
  static Slot& find(Slots& slots, std::uint64_t key, std::uint32_t generation) {
    const std::size_t mask = slots.size() - 1;
    std::size_t i = home(key, mask);
    while (slots[i].generation == generation && slots[i].key != key) i = (i + 1) & mask;
    return slots[i];
  }
  void grow() {
    Slots bigger(slots_.size() * 2, Slot{0, 0, 0, false});
    for (const Slot& s : slots_)
      if (s.generation == generation_) find(bigger, s.key, generation_) = s;
    slots_.swap(bigger);
  }
  Slots slots_;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 1;
};

struct BestFirstOptions {
  bool use_cost = true;  // f = g + weight h; false: f = h (greedy)
  double weight = 1.0;   // 1: A*; above 1: weighted A*, its plans at most `weight` times the cheapest
  // States whose g + h reach this cannot lead to a plan cheaper than one already found.
  double prune_at = std::numeric_limits<double>::infinity();
};

inline SearchResult bestFirst(SearchProblem& problem, const SearchLimits& limits, const BestFirstOptions& options) {
  struct Node {
    StateId state;
    std::int64_t parent;
    ActionId action;
    double g, h;
  };
  struct Entry {
    double f, h;
    std::size_t node;
    std::uint64_t key;  // the state's, so that the next pop's slot can be fetched ahead
    bool operator<(const Entry& o) const { return f != o.f ? f > o.f : (h != o.h ? h > o.h : node > o.node); }
  };
  const auto started = std::chrono::steady_clock::now();
  const bool timed = limits.max_time_s < std::numeric_limits<double>::infinity();
  const auto priority = [&](double g, double h) { return options.use_cost ? g + options.weight * h : h; };
  // One set of buffers per thread, kept from search to search (see KeyTable).
  struct Buffers {
    std::vector<Node, LargePageAllocator<Node>> nodes;
    std::vector<Entry, LargePageAllocator<Entry>> open;  // a binary heap (std::push_heap)
    KeyTable table;
  };
  // Found once: a thread_local named in the loop costs a __tls_get_addr call at each use in a
  // shared object.
  static thread_local Buffers thread_buffers;
  Buffers& buffers = *[]() __attribute__((noinline)) { return &thread_buffers; }();
  auto& nodes = buffers.nodes;
  auto& open = buffers.open;
  KeyTable& table = buffers.table;
  nodes.clear();
  open.clear();
  table.reset();
  const auto push = [&](const Entry& e) {
    open.push_back(e);
    std::push_heap(open.begin(), open.end());
  };

  const StateId start = problem.initial();
  nodes.push_back({start, -1, 0, 0.0, problem.heuristic(start)});
  const std::uint64_t start_key = problem.key(start);
  push({priority(0.0, nodes[0].h), nodes[0].h, 0, start_key});
  table.at(start_key).g = 0.0;

  SearchResult result;
  result.stop = SearchStop::Exhausted;
  std::size_t nearest = 0, goal = SIZE_MAX;
  std::vector<Successor> successors;
  std::vector<std::uint64_t> keys;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end());
    const Entry top = open.back();
    open.pop_back();
    if (!open.empty()) {  // the next pop's node and slot, while this one is expanded
      __builtin_prefetch(&nodes[open.front().node]);
      table.prefetch(open.front().key);
    }
    const Node node = nodes[top.node];
    KeyTable::Slot& slot = table.at(top.key);
    if (slot.closed || node.g > slot.g) continue;  // a stale entry: reached more cheaply since
    slot.closed = true;
    if (node.h < nodes[nearest].h) nearest = top.node;
    if (problem.isGoal(node.state)) {
      goal = top.node;
      result.stop = SearchStop::Goal;
      break;
    }
    if (result.expansions >= limits.max_expansions) {
      result.stop = SearchStop::Expansions;
      break;
    }
    if (timed && (result.expansions & 255) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > limits.max_time_s) {
      result.stop = SearchStop::Time;
      break;
    }
    ++result.expansions;
    successors.clear();
    problem.successors(node.state, successors);
    keys.clear();
    for (const Successor& s : successors) {
      keys.push_back(problem.key(s.state));
      table.prefetch(keys.back());
    }
    for (std::size_t i = 0; i < successors.size(); ++i) {
      const Successor& s = successors[i];
      const double g = node.g + s.cost;
      KeyTable::Slot& seen = table.at(keys[i]);
      if (seen.g <= g) continue;
      const double h = problem.heuristic(s.state);
      if (g + h >= options.prune_at) continue;
      seen.g = g;
      seen.closed = false;  // reached more cheaply than when it was expanded: expand it again
      nodes.push_back({s.state, static_cast<std::int64_t>(top.node), s.action, g, h});
      push({priority(g, h), h, nodes.size() - 1, keys[i]});
    }
  }
  result.reached_goal = goal != SIZE_MAX;
  if (result.reached_goal && options.use_cost) result.suboptimality_bound = options.weight;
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
