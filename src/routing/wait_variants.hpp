#pragma once
// Timings of a candidate route: the same arcs, with waits put in before its last arc.
//
// The paper's candidates (Haba et al. 2022) are routes and their prefixes: an AGV that cannot
// take a route now can only stop short of it for the whole period. In space-time search
// (Silver, "Cooperative Pathfinding", AIIDE 2005) waiting is a move like any other: an AGV may
// wait a step for a junction to clear and then cross it. A route's timings give the period's
// problem those plans. They end on the same nodes as the route's prefixes, so d* prices them
// alike; a wait costs `CandidateOptions::wait_cost` so that, other things equal, an AGV moves
// first (a tie-break: far below one arc's cost).
#include <functional>
#include <vector>

namespace agvroute {

// Variants cap per path: a path of H arcs has O(H^max_waits) timings.
inline constexpr int kMaxWaitVariants = 64;

// Every step sequence (nodes per step, start first, a repeated node is a wait) that takes the
// first k >= 1 arcs of `path` (nodes, start first, no waits) in at most `horizon` steps with
// 1..max_waits waits, all before its last arc, waiting only where `may_wait` allows. Fewest
// waits first, then later waits first; at most kMaxWaitVariants.
std::vector<std::vector<int>> wait_variants(const std::vector<int>& path, int horizon, int max_waits,
                                            const std::function<bool(int)>& may_wait);

}  // namespace agvroute
