#pragma once
// Exact solvers of the period's MILP.
#include <optional>
#include <vector>

#include "routing/problem.hpp"

namespace agvroute {

struct ExactOptions {
  double time_limit_s = 10;  // bounds the whole call; a component cut short keeps its best incumbent
  int threads = 1;           // components solved in parallel; the plan does not depend on it
  bool presolve = true;      // drop dominated routes before CBC (see solve_exact)
};

// What happened to one conflict component of two or more AGVs (after the presolve).
struct ComponentReport {
  int agvs = 0;
  int columns = 0;        // routes left for CBC
  int rows = 0;           // one-route rows + clique rows
  bool proven = false;    // optimum proven
  double objective = 0;   // of the plan returned
  double bound = 0;       // proven lower bound (= objective when proven)
  double gap = 0;         // (objective - bound) / max(1, |objective|)
  double seconds = 0;     // wall-clock of this component
};

struct ExactResult {
  Assignment assignment;
  bool proven_optimal = false;
  bool hit_limit = false;
  double objective = 0;     // of the assignment
  double bound = 0;         // lower bound on the optimum
  double gap = 0;           // (objective - bound) / max(1, |objective|); 0 when proven
  int removed_routes = 0;   // by the presolve
  int limited_components = 0;
  std::vector<ComponentReport> components;  // in order of their smallest AGV index
};

// CBC (COIN-OR branch and cut) through its C++ API.
//  1. Presolve (options.presolve): dominated routes are dropped (routing/dominated_routes.hpp).
//  2. The remaining routes are split into independent conflict components; an AGV alone takes
//     its cheapest route, and every component of two or more AGVs becomes one MILP with one row
//     per (resource, step) shared by two or more AGVs (a clique row; duplicates dropped), the
//     greedy plan (moved onto the remaining routes) as the starting incumbent, probing and
//     clique cuts, and CBC's log silenced.
//  3. Components are solved on `options.threads` threads, largest first; results are merged in
//     component order, so the plan is the same for any thread count whenever no limit is hit.
ExactResult solve_exact(const RoutingProblem& problem, const ExactOptions& options);
// solve_exact with one thread and the presolve.
ExactResult solve_exact_cbc(const RoutingProblem& problem, double time_limit_s);

// The routes the presolve keeps (1) and drops (0), one flag per variable.
std::vector<char> undominated_routes(const RoutingProblem& problem);

// Exhaustive enumeration of all assignments: the reference the tests hold solvers to.
// Returns nothing when the number of assignments exceeds `max_assignments`.
std::optional<Assignment> enumerate_optimum(const RoutingProblem& problem, long long max_assignments = 5'000'000);

}  // namespace agvroute
