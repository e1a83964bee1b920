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
// One pass; every exchange lowers the sum, so it never undoes itself. A loaded AGV's task (and
// its reserved next one) is never swapped.
//
// The pass skips the pairs it knows cannot gain, and makes the same exchanges as checking every
// pair: a pair the last pass left without a gain still has none when both AGVs have come one arc
// closer to their pick-ups since (the two ways fall by 2, the exchanged ways by at most 2: one
// step changes a distance by at most one). Such an AGV is `settled`; the world marks it (an AGV
// that waited, went another way, got a new task, or was exchanged in the last pass is not), and
// only pairs with an unsettled AGV are looked at: O(unsettled x n) look-ups instead of O(n^2)
// (control/tests/task_swap_test.cpp checks the two against each other).
#include <utility>
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

struct SwapCandidate {
  int node = 0;    // node index where the AGV stands
  int pickup = 0;  // node index of its task's pick-up
  // No pair of settled AGVs can gain (see above); false: check all its pairs.
  bool settled = false;
};

// The exchanges to make, in order, as pairs of positions in `heading` (a < b): applying them
// one after the other to the tasks gives every AGV its new pick-up.
std::vector<std::pair<int, int>> uncrossing_swaps(std::vector<SwapCandidate> heading, const DistanceTable& distances);

}  // namespace agvroute
