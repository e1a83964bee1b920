// The fallback by conflict components; see component_fallback.hpp.
#include "control/component_fallback.hpp"

#include <stdexcept>

#include "routing/qubo.hpp"

namespace agvroute {

int replace_broken_components(const RoutingProblem& problem, Assignment& plan, const Assignment& fallback) {
  const int n = problem.num_agvs();
  if (static_cast<int>(fallback.size()) != n) throw std::logic_error("replace_broken_components: fallback size");
  if (static_cast<int>(plan.size()) != n) {
    plan = fallback;
    return static_cast<int>(conflict_components(problem).size());
  }
  // The AGVs without a single route of their own, and both AGVs of every shared claim.
  auto chosen = [&](int i) { return plan[i] >= 0 && plan[i] < problem.group_size(i) ? problem.group_begin[i] + plan[i] : -1; };
  std::vector<char> broken(n, 0);
  for (int i = 0; i < n; ++i) {
    if (chosen(i) < 0) {
      broken[i] = 1;
      continue;
    }
    for (const auto& c : problem.conflicts[chosen(i)])
      if (chosen(problem.agv_of[c.var]) == c.var) broken[i] = broken[problem.agv_of[c.var]] = 1;
  }
  int replaced = 0;
  for (const std::vector<int>& component : conflict_components(problem)) {
    bool any = false;
    for (int i : component) any |= broken[i] != 0;
    if (!any) continue;
    for (int i : component) plan[i] = fallback[i];
    ++replaced;
  }
  return replaced;
}

}  // namespace agvroute
