#pragma once
// The fallback for a plan that breaks a constraint, one conflict component at a time. The
// paper's controller (Haba, Ohzeki & Tanaka, Sci. Rep. 2022) executes the greedy plan instead
// of an infeasible sample, for the whole period. AGVs of different conflict components
// (routing/qubo.hpp, conflict_components) share no claim under any choice of routes, so a plan
// is feasible exactly where each component's part of it is: only the components whose part
// breaks a constraint (an AGV with no single route, or two AGVs claiming the same resource and
// step) need the fallback's routes, and the others keep the solver's.
//
//   Assignment plan = solver's plan;                 // infeasible somewhere
//   int replaced = replace_broken_components(problem, plan, greedy_plan(problem));
//   // plan is feasible if the fallback is; `replaced` components took the fallback's routes
#include "routing/problem.hpp"

namespace agvroute {

// Replaces, in `plan`, the routes of every conflict component whose part of it is infeasible
// by `fallback`'s (a feasible plan of the same problem). Returns how many components that was.
int replace_broken_components(const RoutingProblem& problem, Assignment& plan, const Assignment& fallback);

}  // namespace agvroute
