#pragma once
// Dead ends fill and empty last in, first out: a single-lane spur (control/policies/
// corridor_map.hpp) has one way in and out, so two AGVs in it must never need to pass each
// other. The rule, after openTCS's "single vehicle" blocks (openTCS user's guide, "Blocks"),
// extended to a stack so a spur can hold several AGVs:
//   - the requester nearest the mouth (nobody stands between it and the mouth; then priority,
//     then index) may go in when the dead end is empty, or when every AGV inside is deeper in
//     than the deepest point it must reach (its goal, and its drop-off if that is in here too);
//     with `stack_entry` off, only when the dead end is empty (one AGV at a time);
//   - while one is still heading in, the arc onto its deepest point is closed to the AGVs
//     deeper in, so they cannot come up and meet it;
//   - while anyone is inside or admitted, the mouth is closed to everyone else, and nobody else
//     may end a route on the junction outside it, so a queue never plugs the spur's exit;
//   - when a new task sends an AGV past one deeper in, nobody enters until the yield rule
//     (control/policies/yield_rule.hpp) has sorted them out.
#include "control/policies/corridor_map.hpp"
#include "control/traffic_policy.hpp"

namespace agvroute {

class DeadEndStack final : public TrafficPolicy {
 public:
  DeadEndStack(const CorridorMap& map, int horizon, long closed_arc_cost, bool stack_entry = true)
      : map_(map), horizon_(horizon), closed_arc_cost_(closed_arc_cost), stack_entry_(stack_entry) {}
  void apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) override;

 private:
  // The deepest position AGV i must reach in corridor c before it leaves, or -1.
  int target(const FleetSnapshot& fleet, int i, int c) const;
  // The requester that may enter corridor c now, or -1; `stack` holds the AGVs inside, shallowest first.
  int admitted(const FleetSnapshot& fleet, const TrafficDecisions& decisions, int c, const std::vector<int>& stack,
               const std::vector<CorridorRequest>& requests) const;

  const CorridorMap& map_;
  int horizon_;
  long closed_arc_cost_;
  bool stack_entry_;
};

}  // namespace agvroute
