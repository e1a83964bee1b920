#include "solvers/greedy.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace agvroute {

Assignment greedy_plan(const RoutingProblem& problem, GreedyTieBreak tie_break, GreedyRouteOrder route_order) {
  const int n = problem.num_agvs();
  std::vector<std::vector<int>> order(n);
  for (int i = 0; i < n; ++i) {
    const auto& routes = problem.routes[i];
    std::vector<int>& o = order[i];
    o.resize(routes.size() - 1);
    std::iota(o.begin(), o.end(), 1);
    std::stable_sort(o.begin(), o.end(), [&](int x, int y) {
      if (routes[x].cost != routes[y].cost) return routes[x].cost < routes[y].cost;
      if (route_order == GreedyRouteOrder::candidate_order) return false;  // stable: candidate order
      return routes[x].nodes.size() > routes[y].nodes.size();
    });
    o.push_back(0);
  }
  std::vector<int> place(n, 0);
  Assignment plan(n);
  for (int i = 0; i < n; ++i) plan[i] = order[i][0];
  auto var_of = [&](int i, int route) { return problem.group_begin[i] + route; };
  // Number of other AGVs whose current route conflicts with route `route` of AGV i.
  auto conflicts_with = [&](int i, int route) {
    int count = 0;
    for (const auto& c : problem.conflicts[var_of(i, route)]) {
      const int k = problem.agv_of[c.var];
      if (var_of(k, plan[k]) == c.var) ++count;
    }
    return count;
  };
  auto left = [&](int i) { return static_cast<int>(order[i].size()) - 1 - place[i]; };
  // The lowest-numbered AGV with a conflict one side can resolve is found from a min-heap of
  // AGVs that may have one (checked when they come to the top), so a step costs the conflicts
  // it touches, not a scan of the fleet. Every AGV with such a conflict is queued: all are at
  // the start, and a conflict appears only where an AGV moves onto a new route, which queues
  // it and every AGV whose current route that one conflicts with (routes left only shrink).
  std::vector<int> heap(n);
  std::iota(heap.begin(), heap.end(), 0);  // ascending: already a min-heap
  std::vector<char> queued(n, 1);
  auto queue = [&](int i) {
    if (queued[i]) return;
    queued[i] = 1;
    heap.push_back(i);
    std::push_heap(heap.begin(), heap.end(), std::greater<>());
  };
  while (true) {
    // A pair that both stay put cannot be resolved (the instance breaks the all-stay rule);
    // it is skipped, so the plan stays valid and the caller sees that it is infeasible.
    int first = -1, second = -1;
    while (first < 0 && !heap.empty()) {
      const int i = heap.front();
      for (const auto& c : problem.conflicts[var_of(i, plan[i])]) {
        const int k = problem.agv_of[c.var];
        if (var_of(k, plan[k]) == c.var && (left(i) > 0 || left(k) > 0) && (second < 0 || k < second)) {
          first = i;
          second = k;
        }
      }
      if (first < 0) {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>());
        heap.pop_back();
        queued[i] = 0;
      }
    }
    if (first < 0) return plan;
    auto impact = [&](int i) { return left(i) == 0 ? n + 1 : conflicts_with(i, order[i][place[i] + 1]); };
    const int impact_first = impact(first), impact_second = impact(second);
    int yields;
    if (left(first) == 0) {
      yields = second;
    } else if (left(second) == 0) {
      yields = first;
    } else if (impact_first != impact_second) {
      yields = impact_first < impact_second ? first : second;
    } else if (tie_break == GreedyTieBreak::more_routes_left_yields && left(first) != left(second)) {
      yields = left(first) > left(second) ? first : second;
    } else {
      yields = std::max(first, second);
    }
    plan[yields] = order[yields][++place[yields]];
    queue(yields);
    for (const auto& c : problem.conflicts[var_of(yields, plan[yields])]) {
      const int k = problem.agv_of[c.var];
      if (var_of(k, plan[k]) == c.var) queue(k);
    }
  }
}

}  // namespace agvroute
