#include "control/policies/fault_obstacles.hpp"

#include <algorithm>

namespace agvroute {

void FaultObstacles::apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) {
  const Plant& plant = fleet.plant();
  auto close_for_all_but = [&](int arc, long steps, int except) {
    for (int i = 0; i < fleet.size(); ++i)
      if (i != except) decisions.restrictions[i].closed_arcs.push_back({arc, std::max(1L, steps)});
  };
  for (int i = 0; i < fleet.size(); ++i) {
    const AgvStatus& agv = fleet.agv(i);
    if (agv.broken_steps <= 0) continue;
    decisions.restrictions[i].immobile = true;
    for (int arc : plant.in_arcs(agv.node)) close_for_all_but(arc, agv.broken_steps, i);
  }
  for (const BlockedResource& b : fleet.blocked()) {
    if (b.node >= 0)
      for (int arc : plant.in_arcs(b.node)) close_for_all_but(arc, b.steps, -1);
    if (b.segment >= 0)
      for (int arc = 0; arc < plant.num_arcs(); ++arc)
        if (plant.arc(arc).segment == b.segment) close_for_all_but(arc, b.steps, -1);
  }
}

}  // namespace agvroute
