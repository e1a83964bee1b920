#include "control/fault_traps.hpp"

#include <algorithm>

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
  // Strongly connected parts of the open roads (Tarjan, iterative), the largest kept.
  std::vector<int> index(nodes, -1), low(nodes, 0), part(nodes, -1), stack;
  std::vector<bool> on_stack(nodes, false);
  std::vector<int> part_size;
  int counter = 0;
  for (int root = 0; root < nodes; ++root) {
    if (closed[root] || index[root] >= 0) continue;
    std::vector<std::pair<int, std::size_t>> call{{root, 0}};
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      auto& [v, next] = call.back();
      const auto& out = plant.out_arcs(v);
      if (next < out.size()) {
        const int arc = out[next++];
        if (!open(arc)) continue;
        const int w = plant.arc(arc).to;
        if (index[w] < 0) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        const int id = static_cast<int>(part_size.size());
        part_size.push_back(0);
        for (int w = -1; w != v;) {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          part[w] = id;
          ++part_size[id];
        }
      }
      const int done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
  if (part_size.empty()) return traps;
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
