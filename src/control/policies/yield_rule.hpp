#pragma once
// Who gives way when two AGVs meet head-on on a two-way road.
//
// Two AGVs meet head-on when each one's preferred next node is where the other stands, or
// when each holds the block the other heads into (control/policies/dead_end_stack.hpp,
// corridor_flow.hpp). Plain d* cannot choose between them (backing up is zero-sum), and a fixed
// priority can send the wrong one back, into a dead end. The rule, in the spirit of PIBT's
// priority inheritance (Okumura et al., Artificial Intelligence 310, 2022) but decided once per
// meeting: an AGV outside a corridor gives way to one inside it (it is coming out); otherwise the
// one with the nearer siding — a node off the other's whole preferred path, reachable without
// passing the other — gives way; on equal (or no) sidings the lower priority does. The decision
// is kept until the other has passed (it no longer needs the yielder's node or a node next to
// it), the other's goal changes, or `max_periods` periods have gone by, so the pair does not
// swing back and forth.
//
// Its output, for every solver: the yielder gets `give_way` and the other's path to keep clear
// (a siding route, its goal routes cut before that path, a lower weight) and drops to the bottom
// of the priority order; an AGV that anyone wants to pass gets the path to keep clear too (a
// siding route is offered), without giving way.
#include <vector>

#include "control/policies/corridor_map.hpp"
#include "control/traffic_policy.hpp"

namespace agvroute {

class YieldRule final : public TrafficPolicy {
 public:
  // `corridors`: the corridor map when the block policies run (they go first), else null.
  YieldRule(int agvs, int horizon, const CorridorMap* corridors = nullptr, int max_periods = 5)
      : yield_to_(agvs, -1), since_(agvs, 0), partner_goal_(agvs, -1), horizon_(horizon), corridors_(corridors),
        max_periods_(max_periods) {}
  void apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) override;
  int yielding_to(int agv) const { return yield_to_[agv]; }

  // Whether i gives way to k when they meet: si, sk are their siding distances, ci, ck
  // their corridors (-1: none), ranks their priorities.
  static bool gives_way(int si, int sk, int ci, int ck, double rank_i, double rank_k);

 private:
  void forget_finished(const FleetSnapshot& fleet);
  void decide_meetings(const FleetSnapshot& fleet, const TrafficDecisions& decisions);
  int siding_distance(const FleetSnapshot& fleet, int i, int k) const;

  std::vector<int> yield_to_, since_, partner_goal_;
  int horizon_;
  const CorridorMap* corridors_;
  int max_periods_;
};

}  // namespace agvroute
