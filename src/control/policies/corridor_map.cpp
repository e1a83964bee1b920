#include "control/policies/corridor_map.hpp"

#include <algorithm>

namespace agvroute {

namespace {

std::vector<int> neighbours_of(const Plant& plant, int v) {
  std::vector<int> result;
  for (int a : plant.out_arcs(v)) result.push_back(plant.arc(a).to);
  for (int a : plant.in_arcs(v)) result.push_back(plant.arc(a).from);
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

}  // namespace

namespace {

// Nodes with at most two neighbours, all over two-way roads.
std::vector<bool> lane_nodes(const Plant& plant) {
  std::vector<bool> lane(plant.num_nodes(), true);
  for (int v = 0; v < plant.num_nodes(); ++v) {
    for (int a : plant.out_arcs(v))
      if (!plant.segment_is_two_way(plant.arc(a).segment)) lane[v] = false;
    for (int a : plant.in_arcs(v))
      if (!plant.segment_is_two_way(plant.arc(a).segment)) lane[v] = false;
    if (neighbours_of(plant, v).size() > 2) lane[v] = false;
  }
  return lane;
}

std::vector<int> neighbours_where(const Plant& plant, int v, const std::vector<bool>& lane, bool on_lane) {
  std::vector<int> result;
  for (int w : neighbours_of(plant, v))
    if (lane[w] == on_lane) result.push_back(w);
  return result;
}

// The lane nodes linked to `start` through lane nodes, sorted. Chains are disjoint, so one
// `seen` serves them all.
std::vector<int> chain_members(const Plant& plant, int start, const std::vector<bool>& lane, std::vector<bool>& seen) {
  std::vector<int> members{start}, stack{start};
  seen[start] = true;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int w : neighbours_where(plant, v, lane, true))
      if (!seen[w]) {
        seen[w] = true;
        members.push_back(w);
        stack.push_back(w);
      }
  }
  std::sort(members.begin(), members.end());
  return members;
}

// The chain in order, walked from an end that opens onto a junction, with its ends; a closed
// ring of lanes, or a lane cut off from the rest, has no ends and keeps its sorted order.
CorridorMap::Corridor ordered_corridor(const Plant& plant, const std::vector<int>& members,
                                       const std::vector<bool>& lane) {
  CorridorMap::Corridor corridor;
  int first = -1;
  for (int v : members)
    if (neighbours_where(plant, v, lane, true).size() <= 1 && !neighbours_where(plant, v, lane, false).empty()) {
      first = v;
      break;
    }
  if (first < 0) {
    corridor.nodes = members;
    return corridor;
  }
  for (int v = first, previous = -1; v >= 0;) {
    corridor.nodes.push_back(v);
    int next = -1;
    for (int w : neighbours_where(plant, v, lane, true))
      if (w != previous) next = w;
    previous = v;
    v = next;
  }
  std::vector<int> end_nodes{corridor.nodes.front()};
  if (corridor.nodes.size() > 1) end_nodes.push_back(corridor.nodes.back());
  for (int inside : end_nodes)
    for (int outside : neighbours_where(plant, inside, lane, false))
      corridor.ends.push_back({inside, outside, plant.arc_between(outside, inside), plant.arc_between(inside, outside)});
  return corridor;
}

}  // namespace

CorridorMap::CorridorMap(const Plant& plant) : corridor_(plant.num_nodes(), -1), position_(plant.num_nodes(), -1) {
  const std::vector<bool> lane = lane_nodes(plant);
  std::vector<bool> seen(plant.num_nodes(), false);
  for (int start = 0; start < plant.num_nodes(); ++start) {
    if (!lane[start] || seen[start]) continue;
    Corridor corridor = ordered_corridor(plant, chain_members(plant, start, lane, seen), lane);
    const int id = static_cast<int>(corridors_.size());
    for (std::size_t k = 0; k < corridor.nodes.size(); ++k) {
      corridor_[corridor.nodes[k]] = id;
      position_[corridor.nodes[k]] = static_cast<int>(k);
    }
    corridors_.push_back(std::move(corridor));
  }
}

bool CorridorMap::has_way_round(const Plant& plant, int c, int from) const {
  const Corridor& corridor = corridors_[c];
  const int source = corridor.ends[from].outside, target = corridor.ends[1 - from].outside;
  if (source == target) return true;  // both ends on one junction: nobody needs c to get across
  std::vector<bool> seen(plant.num_nodes(), false);
  std::vector<int> queue{source};
  seen[source] = true;
  for (std::size_t k = 0; k < queue.size(); ++k)
    for (int a : plant.out_arcs(queue[k])) {
      const int v = plant.arc(a).to;
      if (seen[v] || corridor_[v] == c) continue;
      if (v == target) return true;
      seen[v] = true;
      queue.push_back(v);
    }
  return false;
}

CorridorDemand corridor_demand(const CorridorMap& map, const FleetSnapshot& fleet, int horizon) {
  const Plant& plant = fleet.plant();
  const auto& corridors = map.corridors();
  CorridorDemand demand{std::vector<std::vector<int>>(corridors.size()),
                        std::vector<std::vector<CorridorRequest>>(corridors.size())};
  for (int i = 0; i < fleet.size(); ++i) {
    const int c = map.corridor_of(fleet.agv(i).node);
    if (c >= 0) demand.occupants[c].push_back(i);
    const std::vector<int>& path = fleet.preferred_path(i);
    const int look_ahead = std::min<int>(static_cast<int>(path.size()) - 1, 2 * horizon);
    for (int s = 0; s < look_ahead; ++s) {
      const int c_next = map.corridor_of(path[s + 1]);
      if (c_next < 0 || c_next == map.corridor_of(path[s])) continue;
      const auto& ends = corridors[c_next].ends;
      const int arc = plant.arc_between(path[s], path[s + 1]);
      for (std::size_t e = 0; e < ends.size(); ++e)
        if (ends[e].entry_arc == arc) demand.requests[c_next].push_back({i, static_cast<int>(e), s + 1});
      break;
    }
  }
  return demand;
}

int wanted_end(const CorridorMap& map, const FleetSnapshot& fleet, int agv) {
  const int node = fleet.agv(agv).node;
  const int c = map.corridor_of(node);
  const std::vector<int>& path = fleet.preferred_path(agv);
  if (c < 0 || path.size() < 2) return -1;
  const auto& ends = map.corridors()[c].ends;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const int arc = fleet.plant().arc_between(path[s], path[s + 1]);
    for (std::size_t e = 0; e < ends.size(); ++e)
      if (ends[e].exit_arc == arc) return static_cast<int>(e);
    if (map.corridor_of(path[s + 1]) != c) break;
  }
  if (ends.size() == 2)  // the goal is in here: head for the side it lies on
    return map.position(path[1]) > map.position(node) ? 1 : 0;
  return -1;
}

}  // namespace agvroute
