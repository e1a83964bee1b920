#pragma once
// The paper's greedy algorithm (Haba, Ohzeki & Tanaka 2022, Method: "a greedy algorithm to
// derive feasible solutions"), read as follows where the text is silent:
//  - Order: each AGV's moving routes by ascending d*, ties broken by longer route first,
//    then by index; staying put is always last, the fallback that makes the end feasible.
//  - Each AGV starts on the first route of its order.
//  - While some pair conflicts (the lowest-numbered AGV with a conflict, and the lowest-
//    numbered AGV it conflicts with), compute each one's impact value: how many other AGVs
//    its *next* route in order would conflict with. The one with the smaller impact is
//    dismissed, i.e. moves on to its next route; an AGV already staying put cannot move on.
//  - Ties in impact: the AGV with more routes left in its order yields (it has more room to
//    give way, and so the AGV that is short of options keeps moving); then the higher index.
// Every step moves one AGV one place down its order, so it ends within sum_i M_i steps, and
// it always ends feasible: staying put only conflicts with routes entering the AGV's node,
// and those can always move on. On an instance whose all-stay plan itself collides (which
// RoutingProblem::from_json refuses) a pair that both stay put is left as it is: the plan
// returned is still one valid route per AGV, and is_feasible() tells the caller it collides.
#include "routing/problem.hpp"

namespace agvroute {

// How impact ties are broken. `more_routes_left_yields` is agvroute's reading (above);
// `higher_index_yields` is the arbitrary tie-break of a literal reading, kept so that the
// jam it causes can be measured (docs/formulation.md, "Greedy").
enum class GreedyTieBreak { more_routes_left_yields, higher_index_yields };
// How routes of equal d* are ordered. `longer_route_first` is agvroute's reading (above);
// `candidate_order` keeps them in the order the candidates were generated (the paper says
// only "ascending orders of the remaining distance"): solvers/greedy_paper.hpp.
enum class GreedyRouteOrder { longer_route_first, candidate_order };

Assignment greedy_plan(const RoutingProblem& problem,
                       GreedyTieBreak tie_break = GreedyTieBreak::more_routes_left_yields,
                       GreedyRouteOrder route_order = GreedyRouteOrder::longer_route_first);

}  // namespace agvroute
