#include "control/policies/steerable_arcs.hpp"

#include "control/policies/corridor_map.hpp"

namespace agvroute {

std::vector<bool> steerable_arcs(const Plant& plant) {
  std::vector<bool> steerable(plant.num_arcs(), true);
  const CorridorMap map(plant);
  for (int c = 0; c < static_cast<int>(map.corridors().size()); ++c) {
    const CorridorMap::Corridor& corridor = map.corridors()[c];
    const std::vector<int>& nodes = corridor.nodes;
    if (corridor.ends.size() == 1) {  // a dead end: no way round, either way
      steerable[corridor.ends[0].entry_arc] = steerable[corridor.ends[0].exit_arc] = false;
      for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        steerable[plant.arc_between(nodes[k], nodes[k + 1])] = false;
        steerable[plant.arc_between(nodes[k + 1], nodes[k])] = false;
      }
      continue;
    }
    if (corridor.ends.size() != 2) continue;  // a ring of lanes, or cut off
    for (int e = 0; e < 2; ++e) {
      if (map.has_way_round(plant, c, e)) continue;
      const CorridorMap::End &in = corridor.ends[e], &out = corridor.ends[1 - e];
      steerable[in.entry_arc] = steerable[out.exit_arc] = false;
      const bool forward = nodes.front() == in.inside;  // along the nodes' order from end e
      for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const std::size_t from = forward ? k : nodes.size() - 1 - k, to = forward ? k + 1 : nodes.size() - 2 - k;
        steerable[plant.arc_between(nodes[from], nodes[to])] = false;
      }
    }
  }
  return steerable;
}

}  // namespace agvroute
