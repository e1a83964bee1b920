#pragma once
// From fleet state to one period's RoutingProblem: candidate routes, their prefixes, d* and
// occupancy claims. This is the only part of routing that knows the plant.
//
// Candidate routes come from a penalty method: route 1 is a shortest path to the goal; each
// further route is a shortest path after every arc in the first H arcs of the routes found
// so far has its weight raised by `overlap_penalty`. Only the first H arcs are executed in a
// period, so that is where dissimilarity matters; a route that leaves by another arc gives
// the solver a way around a blocked node. Duplicated cut routes are dropped. Each cut route
// is split into all its prefixes (stay put included); identical prefixes are merged.
//
// Occupancy: in step t = 1..H an AGV moving u -> v claims node v and the physical segment
// {u, v}; an AGV waiting at v (also after its route has ended) claims node v.
//
// Objective::paper is exactly the paper's problem (Haba et al. 2022, eq. 3): cost = d*.
// Objective::deadlock_aware (the default, docs/deadlocks.md) adds what the paper lacks on
// two-way roads, all inside the problem so that every solver sees it. On a plant without
// two-way roads it builds the paper's problem but for three things: idle AGVs pay to wander, a
// route that reaches its pick-up within the period goes on towards the drop-off (priced by
// what is left to the drop-off) instead of standing out the period's last steps, and likewise
// a route that reaches its drop-off goes on towards the reserved next pick-up:
//   - route restrictions (routing/route_restrictions.hpp), set by the controller's traffic
//     policies: routes never take a closed arc, and d* is measured with the closed arcs
//     priced in, so an AGV whose way back is closed goes on and round; routes never end on a
//     no-stop node;
//   - priced arcs (route_restrictions.hpp, the controller's congestion prices): they weigh
//     their price in the route searches and in d*, and a route pays for those it takes;
//   - evasion routes: an AGV within H arcs of a two-way road that is blocked (its preferred
//     next node is occupied) or has stalled also gets routes that leave by its other arcs
//     and keep going away for up to H arcs, with their honest, higher d*;
//   - sidings: an AGV with a path to keep clear gets a route to the nearest node off it; one
//     that gives way also has its goal routes cut where they would run onto that path, pays
//     for ending on it, and has weight yield_weight;
//   - optional weights (off by default: they measured no better with the policies):
//     cost = w_i * d*, w_i = 1 + aging * min(stall_i, aging_cap) + priority * rank_i;
//   - an idle AGV heading for a parking place (control/parking.hpp) has that place as its goal
//     and w_i = parking_weight.
//     Weights are > 0, so costs stay >= 0 (routing/qubo.hpp).
#include <algorithm>
#include <vector>

#include "plant/plant.hpp"
#include "routing/problem.hpp"
#include "routing/route_restrictions.hpp"

namespace agvroute {

// What the problem builder needs to know of one AGV (node indices).
struct AgvPlanState {
  int node = 0;         // current node index
  int goal = -1;        // node index of the current goal, or -1 when idle
  int after_goal = 0;   // distance still to go once the goal is reached (pick-up -> drop-off)
  int next_goal = -1;   // node index of the drop-off while heading for the pick-up, else -1
  int after_dropoff = -1;  // loaded with its next task reserved: that task's pick-up (index), else -1
  // Read only by Objective::deadlock_aware:
  int stall_periods = 0;  // consecutive periods with a task and no move
  double rank = 0;        // priority in [0, 1), higher yields less
  bool blocked = false;   // its preferred next node is occupied by another AGV
  bool in_the_way = false;  // idle, and another AGV's preferred next node is its node
  bool parking = false;     // idle, heading for the parking place `goal` (control/parking.hpp)
  RouteRestrictions restrictions;
  // A path another planner suggests (node indices, start first, one per step; a repeated node
  // is a wait): offered as one more candidate, cut where the restrictions forbid it.
  std::vector<int> suggested;
};

enum class Objective { paper, deadlock_aware };

// How a goal route is searched: full (a shortest path to the goal, guided by the distance table;
// an AGV with closed arcs gets its goal's rows under them) or windowed (only the period's H arcs
// are searched and the rest is priced by the distance to the goal, routing/windowed_routes.hpp,
// with closed arcs priced in only within window_radius arcs of the AGV,
// routing/local_distances.hpp: a cost that does not grow with the plant). Both offer a shortest
// route first; they break ties between equal routes differently, windowed ignores the penalty
// method's weights outside the window and closures beyond the radius, so the plans differ.
// RouteSearch::automatic (the default): full while the fleet times the plant's nodes stays
// within kFullRouteSearchBudget, windowed above (effective_route_search). The full search costs
// each AGV a search over the plant, so its period grows with both: on the 15k-node kiva grid it
// takes greedy 0.37 s at 2,000 AGVs (3e7 node-AGVs), on the 50k grid 7.2 s at 10,000 (5e8), where
// the windowed search takes 0.77 s (docs/bench/scale.md, "Windowed route searches"). Below the
// budget the full search keeps its throughput where corridors flow (kiva.map: 6-10 % more goals
// at 100-200 AGVs).
enum class RouteSearch { full, windowed, automatic };
inline constexpr long long kFullRouteSearchBudget = 50'000'000;  // AGVs x plant nodes
inline RouteSearch effective_route_search(RouteSearch search, int agvs, int nodes) {
  if (search != RouteSearch::automatic) return search;
  return static_cast<long long>(agvs) * nodes <= kFullRouteSearchBudget ? RouteSearch::full : RouteSearch::windowed;
}

struct CandidateOptions {
  int horizon = 3;
  int candidates = 3;
  int overlap_penalty = 0;  // 0 = automatic: 2 * horizon
  Objective objective = Objective::deadlock_aware;
  // Parts of Objective::deadlock_aware (each can be switched off to measure it).
  bool evasion_routes = true;
  // The route searches weigh a closed arc by its d* surcharge instead of as forbidden, so the
  // candidates include the way d* prices best (routing/priced_closures.hpp); routes are still
  // cut before a closed arc.
  bool priced_closures = false;
  bool onward_past_pickup = true;  // a goal route that reaches the pick-up goes on towards the drop-off
  // A loaded AGV's next task is reserved for it (the world does that, control/world.hpp) and a
  // goal route that reaches the drop-off goes on towards that task's pick-up.
  bool onward_past_dropoff = true;
  double aging = 0;         // weight added per stalled period
  int aging_cap = 8;        // stalled periods counted at most
  double priority = 0;      // weight spread of the priority order
  double idle_move_cost = 0.5;  // per arc, for an idle AGV stepping out of the way
  double yield_weight = 0.05;   // w_i of an AGV that gives way: any progress of the other outweighs its detour
  double in_the_way_cost = 1;   // added to a giving-way AGV's routes that end on the path to keep clear
  double parking_weight = 0.1;  // w_i of an idle AGV heading for a parking place
  // An AGV with closed arcs gets its goal's distance rows under its closures as its searches'
  // heuristic (routing/guided_search.hpp, WeightedRow) instead of the plant's table, which does
  // not know them. The problem is the same either way (tests); false only measures what the
  // rows save (`bench scale --closure-rows false`).
  bool closure_rows = true;
  // Deadlock-aware: every route also comes with up to this many waits put in before its last
  // arc (routing/wait_variants.hpp), each wait costing wait_cost; 0: prefixes only, as the paper.
  // -1: the solver's default (SolverInfo::max_waits, resolved by the controller); build_problem
  // reads it as 0.
  int max_waits = -1;
  double wait_cost = 0.001;
  // Deadlock-aware: every route of an AGV with a suggested path (PIBT's, AgvPlanState::suggested)
  // other than that path costs this much more, so that among plans the objective cannot tell
  // apart every solver takes PIBT's (0: ties go wherever the solver happens to land). Only on
  // one-way roads (more than H arcs from a two-way road): near two-way roads the traffic
  // policies' choices stand. A tenth of wait_cost: it outweighs a real difference only where
  // more than ten AGVs of one conflict component would leave PIBT's paths for it.
  double suggestion_tie_cost = 1e-4;
  RouteSearch route_search = RouteSearch::automatic;  // resolved by the controller; read as full if not
  // RouteSearch::windowed: closed arcs are priced within this many arcs of the AGV
  // (routing/local_distances.hpp); at least the horizon. Chosen by measurement (docs/bench/
  // scale.md, "Windowed route searches"): 20 costs kiva.map 6-10 % of its goals against the
  // full search at 100-200 AGVs, 12 costs 17-28 %, and 24 doubles the period on the 50k grid.
  int window_radius = 20;
  // Threads building the AGVs' route groups; the problem does not depend on it.
  int threads = 1;
};

// How far a siding is looked for: 4 periods' worth of arcs. The yield rule compares siding
// distances with the same reach as the routes offered.
inline int siding_search_arcs(int horizon) { return 4 * horizon; }

// RouteSearch::windowed: how far from the AGV closed arcs are priced in.
inline int window_radius(const CandidateOptions& options) { return std::max(options.horizon, options.window_radius); }

RoutingProblem build_problem(const Plant& plant, const DistanceTable& distances,
                             const std::vector<AgvPlanState>& fleet, const CandidateOptions& options);

// The weight w_i that multiplies AGV i's remaining distances (1 under Objective::paper).
double route_weight(const AgvPlanState& agv, const CandidateOptions& options);

// Shortest path from `from` to the nearest node not in `keep_clear`, never entering `avoid`,
// at most `max_length` arcs; empty if there is none. Its length is the siding distance.
std::vector<int> siding_path(const Plant& plant, int from, int avoid, const std::vector<int>& keep_clear,
                             int max_length);

// The out-neighbour of `node` an AGV heading for `goal` would take first: least distance to
// the goal, ties to the lowest node index; -1 when idle or already there.
int preferred_next(const Plant& plant, const DistanceTable& distances, int node, int goal);

// Resource numbering used by build_problem: nodes first, then physical segments.
inline int node_resource(int node) { return node; }
inline int segment_resource(const Plant& plant, int segment) { return plant.num_nodes() + segment; }

// The path an AGV at `node` heading for `goal` takes by preferred_next, `node` included.
std::vector<int> preferred_path(const Plant& plant, const DistanceTable& distances, int node, int goal);

// Distance from every node to `goal` when arc a costs 1 + extra[a] (a reverse Dijkstra).
std::vector<long> distances_to(const Plant& plant, int goal, const std::vector<long>& extra);

}  // namespace agvroute
