#pragma once
// Task swaps that undo crossings (issue 13): two AGVs on their way to their pick-ups exchange
// tasks when each is nearer the other's pick-up, so that they no longer cross (and, on a
// single lane, no longer meet head-on). It is the 2-exchange of local search for assignments
// (Croes, "A method for solving traveling-salesman problems", Oper. Res. 6, 1958): in a metric,
// two assignments whose paths cross can always be exchanged for a shorter pair, and the
// exchange is taken whenever the two distances to the pick-ups shrink in sum.
//
// The world applies it after each step's hand-outs when SimulationConfig::task_swaps is on:
// among the working AGVs that have a task and have not picked it up yet, pairs (a, b) in order
// a < b are exchanged while the summed distance to the pick-ups drops by at least one arc.
// One pass, O(n^2) distance look-ups per step; every exchange lowers the sum, so it never
// undoes itself. A loaded AGV's task (and its reserved next one) is never swapped.
#include <utility>
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

struct SwapCandidate {
  int node = 0;    // node index where the AGV stands
  int pickup = 0;  // node index of its task's pick-up
};

// The exchanges to make, in order, as pairs of positions in `heading` (a < b): applying them
// one after the other to the tasks gives every AGV its new pick-up.
std::vector<std::pair<int, int>> uncrossing_swaps(std::vector<SwapCandidate> heading, const DistanceTable& distances);

}  // namespace agvroute
