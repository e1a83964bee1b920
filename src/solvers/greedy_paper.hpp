#pragma once
// The paper's greedy algorithm read as literally as its text allows (Haba, Ohzeki & Tanaka,
// Sci. Rep. 12, 2022, Method, "a greedy algorithm to derive feasible solutions"):
//   1. Allocate the shortest route to each vehicle.
//   2. For any one of the two vehicles that collide, assign the next route: the one whose
//      next route has the smaller impact value (the number of AGVs it would conflict with)
//      is dismissed, i.e. takes its next route.
//   3. Iterate 2 until all collisions are removed.
// Candidate routes are explored "in the ascending orders of the remaining distance" (d*).
// The text says nothing more; this reading adds no rule of its own:
//  - routes of equal d* keep the order in which the candidates were generated (no
//    longer-route-first rule), staying put last (it is the route that "stops on the way" to
//    the end, the fallback that makes the algorithm "always find conflict-free routes");
//  - of two AGVs in conflict, the lowest-numbered one with a conflict and the lowest-numbered
//    AGV it conflicts with; an AGV already staying put cannot move on, so the other does;
//  - a tie in impact value is broken by index (the higher index takes its next route).
// It differs from agvroute's `greedy` (solvers/greedy.hpp) in the last rule, which lets a
// queue form behind an AGV sent to wait at a busy station (the jam docs/formulation.md
// measures for `greedy-literal`), and in the order of routes of equal d*.
//
// How to call:
//   Assignment plan = greedy_paper_plan(problem);   // one route index per AGV, always valid
#include "routing/problem.hpp"

namespace agvroute {

Assignment greedy_paper_plan(const RoutingProblem& problem);

}  // namespace agvroute
