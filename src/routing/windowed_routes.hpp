#pragma once
// Windowed candidate routes: only a route's first H arcs are executed in a period, so only they
// are searched; the rest of the way is priced by its distance to the goal.
//
// After the windowed planning of Li, Tinka, Kiesel, Durham, Kumar & Koenig, "Lifelong
// multi-agent path finding in large-scale warehouses" (AAAI 2021, RHCR): conflicts are resolved
// only within a time window, and the way beyond it is planned without them. Here the window is
// the period's H arcs and the penalty method (routing/candidates.hpp) penalises only arcs inside
// it, so a windowed path is the start of a shortest penalised path unless that path comes back
// into the window after leaving it. What it saves: a search to the goal settles every node on
// every shortest way there (on a grid, the rectangle between AGV and goal), a windowed path only
// a few dozen nodes next to the AGV, whatever the plant's size.
#include <functional>
#include <vector>

#include "plant/plant.hpp"
#include "routing/guided_search.hpp"

namespace agvroute {

// The least-cost windowed path from `from`: at most `depth` arcs, no node twice, ending before
// `depth` arcs only at `goal` or where it cannot go on. Arc a costs 1 + extra.extra(a); the
// path's end v costs beyond(v), its distance on to the goal (>= DistanceTable::kUnreachable: no
// way on). `lower` must never exceed `beyond` (the goal's row of the plant's table does not).
// Ties go to the path found first when each step tries the next nodes by arc cost plus lower
// bound, then by node index: with no extra weight and beyond == lower that is preferred_path's
// start. A branch and bound search; after `budget` nodes expanded it returns the best found.
// Empty when there is no path with a way on.
std::vector<int> windowed_path(const Plant& plant, int from, int goal, int depth, const ArcSurcharges& extra,
                               const DistanceTable::Row& lower, const std::function<long(int)>& beyond,
                               int budget = 4096);

}  // namespace agvroute
