// Presolve of dominated routes; see dominated_routes.hpp for the rule and its source.
#include "routing/dominated_routes.hpp"

#include <algorithm>
#include <numeric>

namespace agvroute {

namespace {

// Whether every live conflict of route `s` is a conflict of route `r` (both lists sorted).
bool conflicts_within(const RoutingProblem& problem, const std::vector<char>& alive, int s, int r) {
  const auto& outer = problem.conflicts[r];
  auto it = outer.begin();
  for (const auto& c : problem.conflicts[s]) {
    if (!alive[c.var]) continue;
    while (it != outer.end() && it->var < c.var) ++it;
    if (it == outer.end() || it->var != c.var) return false;
  }
  return true;
}

}  // namespace

int DominatedRoutes::kept_instead(int v) const {
  while (replaced_by[v] >= 0) v = replaced_by[v];
  return v;
}

DominatedRoutes drop_dominated_routes(const RoutingProblem& problem, bool enabled) {
  DominatedRoutes out;
  out.alive.assign(problem.num_vars(), 1);
  out.replaced_by.assign(problem.num_vars(), -1);
  if (!enabled) return out;
  std::vector<std::vector<int>> order(problem.num_agvs());
  for (int i = 0; i < problem.num_agvs(); ++i) {
    auto& o = order[i];
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) o.push_back(v);
    std::stable_sort(o.begin(), o.end(), [&](int a, int b) { return problem.cost[a] < problem.cost[b]; });
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < problem.num_agvs(); ++i) {
      const auto& o = order[i];
      for (std::size_t p = 1; p < o.size(); ++p) {
        const int r = o[p];
        if (!out.alive[r]) continue;
        for (std::size_t q = 0; q < p; ++q) {
          const int s = o[q];
          if (!out.alive[s] || !conflicts_within(problem, out.alive, s, r)) continue;
          out.alive[r] = 0;
          out.replaced_by[r] = s;
          out.drops.emplace_back(r, s);
          changed = true;
          break;
        }
      }
    }
  }
  return out;
}

std::vector<std::vector<int>> live_components(const RoutingProblem& problem, const std::vector<char>& alive) {
  std::vector<int> parent(problem.num_agvs());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (int v = 0; v < problem.num_vars(); ++v) {
    if (!alive[v]) continue;
    for (const auto& c : problem.conflicts[v]) {
      if (!alive[c.var]) continue;
      const int a = find(problem.agv_of[v]), b = find(problem.agv_of[c.var]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::vector<int>> components;
  std::vector<int> index_of_root(problem.num_agvs(), -1);
  for (int i = 0; i < problem.num_agvs(); ++i) {
    const int root = find(i);
    if (index_of_root[root] < 0) {
      index_of_root[root] = static_cast<int>(components.size());
      components.emplace_back();
    }
    components[index_of_root[root]].push_back(i);
  }
  return components;
}

}  // namespace agvroute
