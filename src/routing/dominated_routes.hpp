#pragma once
// Presolve of dominated routes: a route of an AGV that another of its routes beats in cost and
// in conflicts can be left out of the period's problem without changing its optimum. The
// dominated-column reduction of integer programming presolve (Gamrath, Koch, Martin,
// Miltenberger & Weninger, "Progress in presolving for mixed integer programming", Math. Prog.
// Comp. 7, 2015, section 5), applied to the one-route-per-AGV problem; the exact solver (solvers/exact.hpp) and the annealers' component
// submission (samplers/components.hpp) both start from it.
//
// Route r of an AGV is dropped when another remaining route s of the same AGV costs no more
// (ties: the earlier of the two by (cost, index) stays) and every remaining route of another AGV
// that s shares a claim with, r shares one with too: swapping r for s in any feasible plan keeps
// it feasible and no worse, so some optimum uses no dropped route. Repeated until nothing
// changes, since dropping the routes of one AGV shrinks the conflicts of its neighbours' routes.
// The cheapest route of every AGV that comes first by (cost, index) is never dropped.
//
//   DominatedRoutes reduced = drop_dominated_routes(problem);
//   reduced.alive[v]            1 if route variable v stays
//   reduced.kept_instead(v)     v if alive, else the live route that replaces it in a plan
//   live_components(problem, reduced.alive)   AGVs linked by conflicts between live routes
#include <utility>
#include <vector>

#include "routing/problem.hpp"

namespace agvroute {

struct DominatedRoutes {
  std::vector<char> alive;                 // one flag per route variable
  std::vector<std::pair<int, int>> drops;  // (dropped, kept instead), in the order dropped
  std::vector<int> replaced_by;            // dropped variable -> the variable it was dropped for; -1 if alive

  // The live variable a plan using `v` moves to: the end of the chain of drops from v.
  int kept_instead(int v) const;
};

// With enabled = false every route stays (alive all 1, no drops).
DominatedRoutes drop_dominated_routes(const RoutingProblem& problem, bool enabled = true);

// Components of AGVs linked by conflicts between live routes, each sorted, in order of their
// smallest AGV. With every route alive they are the problem's conflict components.
std::vector<std::vector<int>> live_components(const RoutingProblem& problem, const std::vector<char>& alive);

}  // namespace agvroute
