#pragma once
// A traffic policy: a rule that, each period, looks at the fleet and tells the problem builder
// what each AGV may not do (route restrictions, routing/route_restrictions.hpp). The period
// controller runs its policies in order on one TrafficDecisions; a later policy sees what the
// earlier ones decided. The policies are in control/policies/, one per file; docs/deadlocks.md
// says what each is for and docs/architecture.md how to add one.
#include <vector>

#include "control/fleet_snapshot.hpp"
#include "routing/route_restrictions.hpp"

namespace agvroute {

// Where idle AGVs park (control/parking.hpp).
enum class ParkingMode { off, marked, automatic };

struct TrafficPolicyOptions {
  bool traffic_blocks = true;  // same-direction blocks and last-in-first-out dead ends on single-lane corridors
  // One direction at a time on single-lane corridors (part of traffic_blocks). Switching it off
  // completes ~20 % more tasks on generated two-way grids and aisles, but on RHCR's kiva.map at
  // 200 AGVs 40 % fewer goals (docs/deadlocks.md, "The corridor flow, PIBT's plan and rolling
  // re-planning"), so it stays on, where the traffic contests a corridor.
  bool corridor_flow = true;
  // With it: a corridor has a flow only once contested, while in use and at least
  // corridor_flow_memory periods after its last contest (control/policies/corridor_flow.hpp);
  // false: every corridor in use has one.
  bool corridor_flow_contested = true;
  int corridor_flow_memory = 3;
  // With it: the contests in a row (each at most 3 periods after the one before) that start a
  // flow. 2 before plans came every step; with them the conflict rows and the yield rule settle
  // an occasional face-off, and 4 keeps the flow for corridors contested again and again
  // (docs/deadlocks.md, "Planning every step").
  int corridor_flow_contests = 4;
  // With it: a corridor that is the only way from one of its ends to the other (no way round
  // without it, CorridorMap::has_way_round) gets a flow too. Off by default: closing the only
  // way sends nobody round, it only makes them wait for the flow to turn; there the conflict
  // rows and the yield rule settle who goes first (docs/deadlocks.md, "No flow on a corridor
  // that is the only way").
  bool corridor_flow_only_ways = false;
  // Expected waiting priced into the routes (control/policies/congestion_pricing.hpp): an arc
  // costs congestion_price extra arcs per AGV whose preferred path takes it the other way within
  // its next congestion_lookahead arcs (0: the horizon), at most congestion_cap; 0: off.
  double congestion_price = 1;
  int congestion_lookahead = 0;
  int congestion_cap = 20;
  // Only arcs a price can steer anyone off (control/policies/steerable_arcs.hpp): none of a dead
  // end's, nor of a corridor's direction without a way round; false: every arc.
  bool congestion_steerable_only = true;
  bool dead_end_stack = true;  // a dead end takes AGVs last in, first out (false: one at a time)
  bool sidings = true;         // the yield rule: who gives way in a head-on meeting, and sidings
  int closed_arc_cost = 0;     // d* surcharge of an arc closed for now; 0 = automatic: 2 * horizon
  int drain_after = 2;         // periods AGVs wait at a corridor's closed end before its open end closes too
  int yield_periods = 5;       // periods a yield decision lasts at most
  // The jam rescue (control/jam_rescue.hpp): periods an AGV with a task may stand before PIBT
  // leads it (0 = off), and for how many periods after that it stays led.
  int rescue_after = 3;
  int rescue_hold = 3;
  // Periods an AGV with a task may go without coming closer to its goal, moving or not, before
  // PIBT leads it (control/progress_watch.hpp; 0 = off): the way out of a livelock.
  int rescue_no_progress = 20;
  // PIBT's plan for the period as one more candidate route per AGV (control/pibt_suggestion.hpp).
  bool pibt_candidates = true;
  // Faults: keep AGVs out of the nodes a broken-down AGV or a blocked resource cuts off from the
  // rest of the plant, even those whose goal is there (control/fault_traps.hpp). Acts only while a
  // fault is active. Also obeyed by PIBT (the pibt solver and the jam rescue).
  bool fault_traps = true;
  // Idle AGVs go to parking places (control/parking.hpp): the plant's marked ones by default.
  ParkingMode parking = ParkingMode::marked;
};

struct TrafficDecisions {
  explicit TrafficDecisions(int agvs) : restrictions(agvs), rank(agvs, 0), holder_ahead(agvs, -1) {}
  std::vector<RouteRestrictions> restrictions;  // per AGV
  // Priority in [0, 1), higher yields less: set by the controller, changed by policies.
  std::vector<double> rank;
  // The AGV holding the block each AGV is heading into (so it waits for that one), or -1.
  std::vector<int> holder_ahead;
};

class TrafficPolicy {
 public:
  virtual ~TrafficPolicy() = default;
  virtual void apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) = 0;
};

}  // namespace agvroute
