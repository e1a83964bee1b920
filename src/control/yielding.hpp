#pragma once
// Who yields when two AGVs meet head-on on a two-way road (issue 6, docs/deadlocks.md).
//
// Two AGVs meet head-on when each one's preferred next node is where the other stands. Plain
// d* cannot choose between them (backing up is zero-sum), and a fixed priority can send the
// wrong one back, into a dead end. The rule: the one with the nearer siding — a node off the
// other's whole shortest path, reachable without passing the other — yields; on equal (or
// no) sidings the lower priority yields. The decision is kept until the other has passed (it
// no longer needs the yielder's node or a node next to it), the other's goal changes, or
// `max_periods` periods have gone by, so the pair does not swing back and forth.
//
// The rule lives in the problem, for every solver: the yielder gets a siding route, loses
// the goal routes that run onto the other's path, and drops to the bottom of the priority
// order (routing/candidates.hpp); an AGV that anyone wants to pass gets the siding route too.
#include <vector>

#include "plant/plant.hpp"
#include "control/traffic_blocks.hpp"
#include "routing/candidates.hpp"

namespace agvroute {

class YieldRule {
 public:
  explicit YieldRule(int agvs, int max_periods = 5) : yield_to_(agvs, -1), since_(agvs, 0), partner_goal_(agvs, -1),
                                                      max_periods_(max_periods) {}
  // `fleet` comes with node, goal and base rank set; this sets keep_clear, pusher_node and
  // yielding, and moves yielders to the bottom of the ranks.
  // At a corridor's end the AGV outside yields to the one coming out. With `blocks` (already
  // applied this period), an AGV also meets the one holding the block it heads into.
  void apply(const Plant& plant, const DistanceTable& distances, std::vector<AgvPlanState>& fleet, int period,
             int horizon, const TrafficBlocks* blocks = nullptr);
  int yielding_to(int agv) const { return yield_to_[agv]; }

 private:
  std::vector<int> yield_to_, since_, partner_goal_;
  int max_periods_;
};

}  // namespace agvroute
