#pragma once
// Faults as obstacles (control/faults.hpp): the controller plans from what it sees. A
// broken-down AGV gets only its stay-put route and its node is closed to everyone else; a
// blocked node or road segment is closed to everyone. In d*, each closed arc costs the steps it
// is expected to stay closed, so an AGV waits for a short block and goes round a long one,
// as a fleet manager re-routes around a vehicle that reports an error. An AGV that cannot reach
// its goal at all while the obstacles last may not end a route on a junction (a node of more
// than two roads): waiting there for the obstacle to clear would plug everyone else's way. With
// `keep_out_of_traps`, the arcs into the nodes the obstacles cut off from the rest of the plant
// (control/fault_traps.hpp) are closed too, for every AGV whose goal is not in there.
#include "control/traffic_policy.hpp"

namespace agvroute {

class FaultObstacles final : public TrafficPolicy {
 public:
  explicit FaultObstacles(bool keep_out_of_traps = true) : keep_out_of_traps_(keep_out_of_traps) {}
  void apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) override;

 private:
  bool keep_out_of_traps_;
};

}  // namespace agvroute
