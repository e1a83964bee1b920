#include "control/policies/fault_obstacles.hpp"

#include <algorithm>

#include "control/fault_traps.hpp"

namespace agvroute {

namespace {

// Whether `goal` can be reached from `from` without entering an obstacle node.
bool reaches(const Plant& plant, int from, int goal, const std::vector<bool>& obstacle) {
  std::vector<bool> seen(plant.num_nodes(), false);
  std::vector<int> stack{from};
  seen[from] = true;
  while (!stack.empty() && !seen[goal]) {
    const int v = stack.back();
    stack.pop_back();
    for (int a : plant.out_arcs(v))
      if (const int w = plant.arc(a).to; !seen[w] && !obstacle[w]) {
        seen[w] = true;
        stack.push_back(w);
      }
  }
  return seen[goal];
}

}  // namespace

void FaultObstacles::apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) {
  const Plant& plant = fleet.plant();
  const bool any_broken =
      std::any_of(fleet.agvs().begin(), fleet.agvs().end(), [](const AgvStatus& a) { return a.broken_steps > 0; });
  if (!any_broken && fleet.blocked().empty()) return;  // a fault-free floor: nothing to do
  auto close_for_all_but = [&](int arc, long steps, int except) {
    for (int i = 0; i < fleet.size(); ++i)
      if (i != except) decisions.restrictions[i].closed_arcs.push_back({arc, std::max(1L, steps)});
  };
  std::vector<bool> obstacle(plant.num_nodes(), false);
  for (int i = 0; i < fleet.size(); ++i) {
    const AgvStatus& agv = fleet.agv(i);
    if (agv.broken_steps <= 0) continue;
    decisions.restrictions[i].immobile = true;
    obstacle[agv.node] = true;
    for (int arc : plant.in_arcs(agv.node)) close_for_all_but(arc, agv.broken_steps, i);
  }
  for (const BlockedResource& b : fleet.blocked()) {
    if (b.node >= 0) {
      obstacle[b.node] = true;
      for (int arc : plant.in_arcs(b.node)) close_for_all_but(arc, b.steps, -1);
    }
    if (b.segment >= 0)
      for (int arc = 0; arc < plant.num_arcs(); ++arc)
        if (plant.arc(arc).segment == b.segment) close_for_all_but(arc, b.steps, -1);
  }
  // Nobody drives into a trap: it would stay there until the obstacle clears, and with tasks
  // at stations inside, one AGV after another would follow it in. An AGV whose goal is inside
  // counts as cut off from it (below), so it keeps off the junctions while it waits.
  if (keep_out_of_traps_)
    if (const FaultTraps traps = fault_traps(fleet); traps.any()) {
      std::vector<int> entries;
      for (int arc = 0; arc < plant.num_arcs(); ++arc)
        if (traps.trapped[plant.arc(arc).to] && !traps.trapped[plant.arc(arc).from]) entries.push_back(arc);
      for (int i = 0; i < fleet.size(); ++i) {
        const AgvStatus& agv = fleet.agv(i);
        if (agv.broken_steps > 0 || traps.trapped[agv.node]) continue;
        for (int arc : entries) decisions.restrictions[i].closed_arcs.push_back({arc, std::max(1L, traps.steps)});
      }
      for (int v = 0; v < plant.num_nodes(); ++v)
        if (traps.trapped[v]) obstacle[v] = true;
    }
  // An AGV that cannot reach its goal while the obstacles last must not wait for them on a
  // junction (a node of more than two roads): there it would plug the roads of everyone else.
  std::vector<int> junctions;
  for (int v = 0; v < plant.num_nodes(); ++v)
    if (plant.in_arcs(v).size() + plant.out_arcs(v).size() > 2) junctions.push_back(v);
  for (int i = 0; i < fleet.size(); ++i) {
    const AgvStatus& agv = fleet.agv(i);
    if (agv.goal < 0 || agv.broken_steps > 0 || obstacle[agv.node] || reaches(plant, agv.node, agv.goal, obstacle)) continue;
    for (int v : junctions) decisions.restrictions[i].no_stop.push_back(v);
  }
}

}  // namespace agvroute
