#pragma once
// Same-direction blocks on single-lane through corridors (a corridor with two ends,
// control/policies/corridor_map.hpp), after openTCS's "same direction" blocks (openTCS user's
// guide, "Blocks"): while AGVs are in the corridor, all travel the same way, and the arcs
// against that flow (the far end's entry included) are closed to everyone.
//   - The flow follows the AGVs inside: where all want the same end, it goes there; otherwise it
//     stays, or follows the highest priority. An empty corridor with requests at both ends is
//     entered from the side that has waited longer, then from the side a pending flow keeps
//     its entrants on, then from the nearest requester's side.
//   - An AGV inside whose goal lies behind it goes on and round: the arcs back are closed for it
//     with a surcharge of more than any way round in d*, so going on is progress.
//   - The drain: when AGVs have waited `drain_after` periods at the closed end, the open end
//     closes too, so the corridor empties and the flow can turn.
//   - Nobody outside may end a route on the junction the flow comes out onto.
//   - With `contested_memory` > 0 (the default's 3), a corridor gets a flow only where the traffic
//     asks for one: once it has been contested in `contests` periods (the default's 4,
//     TrafficPolicyOptions::corridor_flow_contests), each at most 3 after the one before; the flow then
//     lasts while AGVs are in the corridor or heading in, and at least `contested_memory`
//     periods after the last contest. Contested: AGVs inside want both ends, or an AGV on the
//     junction in front of an end heads in there while those inside want to leave by it, or
//     AGVs stand in front of both ends of the empty corridor, heading in.
//     Elsewhere the problem's conflict rows and the yield rule settle who goes first. (Measured
//     in docs/deadlocks.md, "A corridor flow where the traffic asks for one": on two-way grids
//     and aisles a flow everywhere loses a quarter of the tasks; no flow at all loses a quarter to two
//     thirds of the goals on RHCR's kiva.map at 200 AGVs, to head-on meetings in its one-cell
//     connectors.)
//   - Unless `only_ways` is set, a corridor that is the only way from one of its ends to the
//     other (CorridorMap::has_way_round; on plants with one-way roads, many are) never gets a
//     flow: closing it against the flow would send nobody round, only make them wait at its end
//     until the flow turns. The conflict rows and the yield rule settle who goes first there
//     (docs/deadlocks.md, "No flow on a corridor that is the only way": +3-4 % tasks for exact on
//     generated random plants; every corridor of kiva.map has a way round).
#include <array>
#include <vector>

#include "control/policies/corridor_map.hpp"
#include "control/traffic_policy.hpp"

namespace agvroute {

class CorridorFlow final : public TrafficPolicy {
 public:
  CorridorFlow(const CorridorMap& map, int horizon, long closed_arc_cost, int drain_after = 2,
               int contested_memory = 0, int contests = 2, bool only_ways = false)
      : map_(map), horizon_(horizon), closed_arc_cost_(closed_arc_cost), drain_after_(drain_after),
        contested_memory_(contested_memory), contests_(contests), only_ways_(only_ways),
        may_flow_(map.corridors().size(), -1), flow_to_(map.corridors().size(), -1),
        held_(map.corridors().size(), {0, 0}), at_start_(map.corridors().size(), {0, 0}),
        contested_until_(map.corridors().size(), -1), last_contest_(map.corridors().size(), -1), streak_(map.corridors().size(), 0) {}
  void apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) override;
  // The end (0 or 1) corridor c's traffic flows to, or -1 while it is free.
  int flow_to(int c) const { return flow_to_[c]; }

 private:
  // Picks the flow of corridor c for this period.
  void choose_flow(const FleetSnapshot& fleet, const TrafficDecisions& decisions, int c,
                   const std::vector<int>& occupants, const std::vector<CorridorRequest>& requests,
                   const std::vector<std::vector<CorridorRequest>>& at_end);
  // Whether a corridor with these AGVs inside and these requests at its ends is contested now
  // (see the class comment).
  bool contested(const FleetSnapshot& fleet, const std::vector<int>& occupants,
                 const std::vector<std::vector<CorridorRequest>>& at_end) const;
  // Whether corridor c may get a flow (see the class comment); decided once, when first asked.
  bool may_flow(const Plant& plant, int c);
  // Closes what runs against the flow; returns which entries are closed.
  std::vector<bool> close_against_flow(const FleetSnapshot& fleet, TrafficDecisions& decisions, int c,
                                       bool occupied);

  const CorridorMap& map_;
  int horizon_;
  long closed_arc_cost_;
  static constexpr int kRecontest = 3;  // periods at most between two contests of a run
  int drain_after_;
  int contested_memory_;
  int contests_;  // contests in a run that start a flow
  bool only_ways_;
  std::vector<signed char> may_flow_;             // [corridor]: -1 not yet asked, else may_flow's answer
  std::vector<int> flow_to_;                      // [corridor]
  std::vector<std::array<int, 2>> held_;          // [corridor][end]: periods a requester has waited there
  // held_ counts periods, not plans: with rolling re-planning (several plans a period) every plan
  // of a period decides by the count its first plan saw, and only the first plan counts on.
  std::vector<std::array<int, 2>> at_start_;
  std::vector<int> contested_until_;  // [corridor]: the last period its flow lasts for sure, -1 before any
  std::vector<int> last_contest_;     // [corridor]: the last period it was contested, or -1
  std::vector<int> streak_;           // [corridor]: contests in its current run, each within kRecontest of the last
  int counted_period_ = -1;
};

}  // namespace agvroute
