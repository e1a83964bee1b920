#include "control/fault_traps.hpp"

#include <algorithm>

#include "plant/strong_components.hpp"

namespace agvroute {

FaultTraps fault_traps(const FleetSnapshot& fleet) {
  const Plant& plant = fleet.plant();
  const int nodes = plant.num_nodes();
  std::vector<bool> closed(nodes, false), shut(plant.num_segments(), false);
  FaultTraps traps;
  bool any = false;
  for (const AgvStatus& agv : fleet.agvs())
    if (agv.broken_steps > 0) {
      closed[agv.node] = any = true;
      traps.steps = std::max<long>(traps.steps, agv.broken_steps);
    }
  for (const BlockedResource& b : fleet.blocked()) {
    if (b.node >= 0) closed[b.node] = true;
    if (b.segment >= 0) shut[b.segment] = true;
    any = true;
    traps.steps = std::max<long>(traps.steps, b.steps);
  }
  if (!any) return traps;
  auto open = [&](int arc) {
    const auto& a = plant.arc(arc);
    return !closed[a.from] && !closed[a.to] && !shut[a.segment];
  };
  // Strongly connected parts of the open roads, the largest kept.
  std::vector<std::vector<int>> out(nodes);
  for (int v = 0; v < nodes; ++v)
    if (!closed[v])
      for (int arc : plant.out_arcs(v))
        if (open(arc)) out[v].push_back(plant.arc(arc).to);
  const StrongComponents parts = strong_components(out);
  const std::vector<int>& part = parts.of;
  std::vector<int> part_size(parts.count, 0);
  for (int v = 0; v < nodes; ++v)
    if (!closed[v]) ++part_size[part[v]];
  if (std::all_of(part_size.begin(), part_size.end(), [](int size) { return size == 0; })) return traps;
  const int main = static_cast<int>(std::max_element(part_size.begin(), part_size.end()) - part_size.begin());
  // Who reaches the main part: backwards from it along open roads.
  std::vector<bool> reaches(nodes, false);
  std::vector<int> todo;
  for (int v = 0; v < nodes; ++v)
    if (part[v] == main) {
      reaches[v] = true;
      todo.push_back(v);
    }
  while (!todo.empty()) {
    const int v = todo.back();
    todo.pop_back();
    for (int arc : plant.in_arcs(v))
      if (const int u = plant.arc(arc).from; open(arc) && !reaches[u]) {
        reaches[u] = true;
        todo.push_back(u);
      }
  }
  traps.trapped.assign(nodes, false);
  bool trapped_any = false;
  for (int v = 0; v < nodes; ++v)
    if (!closed[v] && !reaches[v]) traps.trapped[v] = trapped_any = true;
  if (!trapped_any) traps.trapped.clear();
  return traps;
}

}  // namespace agvroute
