#include "control/policies/dead_end_stack.hpp"

#include <algorithm>
#include <tuple>

namespace agvroute {

int DeadEndStack::target(const FleetSnapshot& fleet, int i, int c) const {
  int deepest = -1;
  for (int node : {fleet.agv(i).goal, fleet.agv(i).next_goal})
    if (node >= 0 && map_.corridor_of(node) == c) deepest = std::max(deepest, map_.position(node));
  return deepest;
}

int DeadEndStack::admitted(const FleetSnapshot& fleet, const TrafficDecisions& decisions, int c,
                           const std::vector<int>& stack, const std::vector<CorridorRequest>& requests) const {
  const int shallowest =
      stack.empty() ? static_cast<int>(map_.corridors()[c].nodes.size()) : map_.position(fleet.agv(stack[0]).node);
  if (!stack_entry_ && !stack.empty()) return -1;  // one at a time
  // Only the nearest requester may go in: one further back waits behind it anyway.
  const CorridorRequest* best = nullptr;
  for (const CorridorRequest& r : requests)
    if (!best || std::tuple(r.distance, -decisions.rank[r.agv], r.agv) <
                     std::tuple(best->distance, -decisions.rank[best->agv], best->agv))
      best = &r;
  if (!best) return -1;
  const int deepest = target(fleet, best->agv, c);
  return stack.empty() || (deepest >= 0 && deepest < shallowest) ? best->agv : -1;
}

void DeadEndStack::apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) {
  const Plant& plant = fleet.plant();
  const CorridorDemand demand = corridor_demand(map_, fleet, horizon_);
  for (int c = 0; c < static_cast<int>(map_.corridors().size()); ++c) {
    const CorridorMap::Corridor& corridor = map_.corridors()[c];
    if (corridor.ends.size() != 1) continue;
    std::vector<int> stack = demand.occupants[c];  // shallowest first
    std::sort(stack.begin(), stack.end(),
              [&](int a, int b) { return map_.position(fleet.agv(a).node) < map_.position(fleet.agv(b).node); });
    bool consistent = true;  // nobody needs to get past the AGV deeper in than itself
    for (std::size_t k = 0; k + 1 < stack.size(); ++k)
      consistent = consistent && target(fleet, stack[k], c) < map_.position(fleet.agv(stack[k + 1]).node);
    // Otherwise a new task sends someone past an AGV deeper in: nobody enters, the yield rule acts.
    const int entrant = consistent ? admitted(fleet, decisions, c, stack, demand.requests[c]) : -1;
    if (entrant >= 0) stack.insert(stack.begin(), entrant);
    // Whoever is still heading in keeps the ones deeper in from coming up to its target.
    for (std::size_t k = 0; consistent && k + 1 < stack.size(); ++k) {
      const int t = target(fleet, stack[k], c);
      const int node = fleet.agv(stack[k]).node;
      const int at = map_.corridor_of(node) == c ? map_.position(node) : -1;
      if (t <= at) continue;
      const int arc = plant.arc_between(corridor.nodes[t + 1], corridor.nodes[t]);
      for (std::size_t d = k + 1; d < stack.size(); ++d)
        decisions.restrictions[stack[d]].closed_arcs.push_back({arc, closed_arc_cost_});
    }
    auto member = [&](int i) { return std::find(stack.begin(), stack.end(), i) != stack.end(); };
    for (const CorridorRequest& r : demand.requests[c])
      if (!member(r.agv) && !stack.empty()) decisions.holder_ahead[r.agv] = stack[0];
    if (stack.empty()) continue;
    const CorridorMap::End& mouth = corridor.ends[0];
    for (int i = 0; i < fleet.size(); ++i)
      if (!member(i)) {
        decisions.restrictions[i].closed_arcs.push_back({mouth.entry_arc, closed_arc_cost_});
        decisions.restrictions[i].no_stop.push_back(mouth.outside);
      }
  }
}

}  // namespace agvroute
