#include "control/traffic_blocks.hpp"

#include <algorithm>
#include <cstdlib>
#include <tuple>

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

std::vector<int> preferred_path(const Plant& plant, const DistanceTable& distances, int node, int goal) {
  std::vector<int> path{node};
  if (goal < 0) return path;
  for (int v = node; v != goal && static_cast<int>(path.size()) <= plant.num_nodes();) {
    v = preferred_next(plant, distances, v, goal);
    if (v < 0) break;
    path.push_back(v);
  }
  return path;
}

CorridorMap::CorridorMap(const Plant& plant) : corridor_(plant.num_nodes(), -1), position_(plant.num_nodes(), -1) {
  const int n = plant.num_nodes();
  std::vector<bool> lane(n, true);
  for (int v = 0; v < n; ++v) {
    for (int a : plant.out_arcs(v))
      if (!plant.segment_is_two_way(plant.arc(a).segment)) lane[v] = false;
    for (int a : plant.in_arcs(v))
      if (!plant.segment_is_two_way(plant.arc(a).segment)) lane[v] = false;
    if (neighbours_of(plant, v).size() > 2) lane[v] = false;
  }
  auto lane_neighbours = [&](int v) {
    std::vector<int> result;
    for (int w : neighbours_of(plant, v))
      if (lane[w]) result.push_back(w);
    return result;
  };
  auto outside_neighbours = [&](int v) {
    std::vector<int> result;
    for (int w : neighbours_of(plant, v))
      if (!lane[w]) result.push_back(w);
    return result;
  };
  for (int start = 0; start < n; ++start) {
    if (!lane[start] || corridor_[start] >= 0) continue;
    // Collect the chain, then walk it from an end that opens onto a junction.
    std::vector<int> members{start}, stack{start};
    std::vector<bool> seen(n, false);
    seen[start] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : lane_neighbours(v))
        if (!seen[w]) {
          seen[w] = true;
          members.push_back(w);
          stack.push_back(w);
        }
    }
    std::sort(members.begin(), members.end());
    int first = -1;
    for (int v : members)
      if (lane_neighbours(v).size() <= 1 && !outside_neighbours(v).empty()) {
        first = v;
        break;
      }
    Corridor corridor;
    if (first < 0) {  // a closed ring of lanes, or a lane cut off from the rest: no ends
      corridor.nodes = members;
    } else {
      for (int v = first, previous = -1; v >= 0;) {
        corridor.nodes.push_back(v);
        int next = -1;
        for (int w : lane_neighbours(v))
          if (w != previous) next = w;
        previous = v;
        v = next;
      }
    }
    const int id = static_cast<int>(corridors_.size());
    for (std::size_t k = 0; k < corridor.nodes.size(); ++k) {
      corridor_[corridor.nodes[k]] = id;
      position_[corridor.nodes[k]] = static_cast<int>(k);
    }
    if (first >= 0) {
      std::vector<int> end_nodes{corridor.nodes.front()};
      if (corridor.nodes.size() > 1) end_nodes.push_back(corridor.nodes.back());
      for (int inside : end_nodes)
        for (int outside : outside_neighbours(inside))
          corridor.ends.push_back({inside, outside, plant.arc_between(outside, inside), plant.arc_between(inside, outside)});
    }
    corridors_.push_back(std::move(corridor));
  }
}

TrafficBlocks::TrafficBlocks(const Plant& plant, bool stack_entry, int drain_after)
    : map_(plant), flow_to_(map_.corridors().size(), -1),
      held_(map_.corridors().size(), std::vector<int>(2, 0)), drain_after_(drain_after), stack_entry_(stack_entry) {}

void TrafficBlocks::apply(const Plant& plant, const DistanceTable& distances, std::vector<AgvPlanState>& fleet,
                          int horizon) {
  const int n = static_cast<int>(fleet.size());
  const auto& corridors = map_.corridors();
  const int count = static_cast<int>(corridors.size());
  struct Request {
    int agv, end, distance;
  };
  std::vector<std::vector<Request>> requests(count);
  std::vector<std::vector<int>> occupants(count);
  std::vector<int> wants_end(n, -1);  // for AGVs inside a corridor: the end they head for
  holder_ahead_.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    AgvPlanState& agv = fleet[i];
    agv.closed_arcs.clear();
    agv.no_return_arcs.clear();
    agv.no_stop.clear();
    const int c = map_.corridor_of(agv.node);
    if (c >= 0) occupants[c].push_back(i);
    const std::vector<int> path = preferred_path(plant, distances, agv.node, agv.goal);
    if (c >= 0 && path.size() >= 2) {
      const auto& ends = corridors[c].ends;
      for (std::size_t s = 0; s + 1 < path.size() && wants_end[i] < 0; ++s) {
        const int arc = plant.arc_between(path[s], path[s + 1]);
        for (std::size_t e = 0; e < ends.size(); ++e)
          if (ends[e].exit_arc == arc) wants_end[i] = static_cast<int>(e);
        if (wants_end[i] < 0 && map_.corridor_of(path[s + 1]) != c) break;
      }
      if (wants_end[i] < 0 && ends.size() == 2)  // the goal is in here: head for the side it lies on
        wants_end[i] = map_.position(path[1]) > map_.position(agv.node) ? 1 : 0;
    }
    // The next block it heads into (after leaving the one it is in).
    const int look_ahead = std::min<int>(static_cast<int>(path.size()) - 1, 2 * horizon);
    for (int s = 0; s < look_ahead; ++s) {
      const int c_next = map_.corridor_of(path[s + 1]);
      if (c_next < 0 || c_next == map_.corridor_of(path[s])) continue;
      const auto& ends = corridors[c_next].ends;
      const int arc = plant.arc_between(path[s], path[s + 1]);
      for (std::size_t e = 0; e < ends.size(); ++e)
        if (ends[e].entry_arc == arc) requests[c_next].push_back({i, static_cast<int>(e), s + 1});
      break;
    }
  }
  auto close_for = [&](int arc, auto&& applies) {
    for (int i = 0; i < n; ++i)
      if (applies(i)) fleet[i].closed_arcs.push_back(arc);
  };
  // Against the flow of the corridor an AGV is in: closed for as long as it is in there.
  auto close_behind = [&](int arc, int c) {
    for (int i = 0; i < n; ++i)
      if (map_.corridor_of(fleet[i].node) == c)
        fleet[i].no_return_arcs.push_back(arc);
      else
        fleet[i].closed_arcs.push_back(arc);
  };
  auto no_stop_for = [&](int node, auto&& applies) {
    for (int i = 0; i < n; ++i)
      if (applies(i)) fleet[i].no_stop.push_back(node);
  };
  auto everyone = [](int) { return true; };
  // Nearest first (nobody stands between it and the entry), then priority, then index.
  auto better_request = [&](const Request& a, const Request& b) {
    return std::tuple(a.distance, -fleet[a.agv].rank, a.agv) < std::tuple(b.distance, -fleet[b.agv].rank, b.agv);
  };

  for (int c = 0; c < count; ++c) {
    const auto& corridor = corridors[c];
    const auto& occ = occupants[c];
    auto inside = [&](int i) { return map_.corridor_of(fleet[i].node) == c; };
    auto outside = [&](int i) { return !inside(i); };
    if (corridor.ends.size() == 1) {  // a dead end: a stack, last in, first out
      const CorridorMap::End& mouth = corridor.ends[0];
      // The deepest position an AGV must reach in here before it leaves (-1: none).
      auto target = [&](int i) {
        int deepest = -1;
        for (int node : {fleet[i].goal, fleet[i].next_goal})
          if (node >= 0 && map_.corridor_of(node) == c) deepest = std::max(deepest, map_.position(node));
        return deepest;
      };
      std::vector<int> stack = occ;  // shallowest first
      std::sort(stack.begin(), stack.end(),
                [&](int a, int b) { return map_.position(fleet[a].node) < map_.position(fleet[b].node); });
      bool consistent = true;  // nobody needs to get past the AGV deeper in than itself
      for (std::size_t k = 0; k + 1 < stack.size(); ++k)
        consistent = consistent && target(stack[k]) < map_.position(fleet[stack[k + 1]].node);
      int admitted = -1;
      if (consistent) {
        const int shallowest = stack.empty() ? static_cast<int>(corridor.nodes.size())
                                             : map_.position(fleet[stack[0]].node);
        const bool one_at_a_time = !stack_entry_ && !stack.empty();
        // Only the nearest requester may go in: one further back waits behind it anyway.
        const Request* best = nullptr;
        for (const Request& r : requests[c])
          if (!best || better_request(r, *best)) best = &r;
        if (best && !one_at_a_time &&
            (stack.empty() || (target(best->agv) >= 0 && target(best->agv) < shallowest)))
          admitted = best->agv;
      }  // else a new task sends someone past an AGV deeper in: nobody enters, the yield rule acts
      if (admitted >= 0) stack.insert(stack.begin(), admitted);
      // Whoever is still heading in keeps the ones deeper in from coming up to its target.
      for (std::size_t k = 0; consistent && k + 1 < stack.size(); ++k) {
        const int t = target(stack[k]);
        const int at = map_.corridor_of(fleet[stack[k]].node) == c ? map_.position(fleet[stack[k]].node) : -1;
        if (t <= at) continue;
        const int arc = plant.arc_between(corridor.nodes[t + 1], corridor.nodes[t]);
        for (std::size_t d = k + 1; d < stack.size(); ++d) fleet[stack[d]].closed_arcs.push_back(arc);
      }
      auto member = [&](int i) { return std::find(stack.begin(), stack.end(), i) != stack.end(); };
      for (const Request& r : requests[c])
        if (!member(r.agv) && !stack.empty()) holder_ahead_[r.agv] = stack[0];
      if (!stack.empty()) {
        close_for(mouth.entry_arc, [&](int i) { return !member(i); });
        no_stop_for(mouth.outside, [&](int i) { return !member(i); });
      }
      continue;
    }
    if (corridor.ends.size() != 2) continue;
    std::vector<std::vector<Request>> at_end(2);
    for (const Request& r : requests[c]) at_end[r.end].push_back(r);
    if (!occ.empty()) {
      // When all AGVs inside want the same end, the flow goes there (nobody inside meets
      // anybody); otherwise it stays as it is, or follows the highest priority.
      int agreed = -2;
      for (int i : occ)
        if (wants_end[i] >= 0) agreed = agreed == -2 || agreed == wants_end[i] ? wants_end[i] : -1;
      if (agreed >= 0) {
        flow_to_[c] = agreed;
      } else if (flow_to_[c] < 0) {
        int leader = occ[0];
        for (int i : occ)
          if (fleet[i].rank > fleet[leader].rank) leader = i;
        flow_to_[c] = wants_end[leader] >= 0 ? wants_end[leader] : 1;
      }
    } else if (requests[c].empty()) {
      flow_to_[c] = -1;
    } else {
      // The side that has waited longer enters; then a pending flow keeps its entrants;
      // then the nearest requester decides.
      int enter = -1;
      if (at_end[0].empty() != at_end[1].empty()) {
        enter = at_end[0].empty() ? 1 : 0;
      } else if (held_[c][0] != held_[c][1]) {
        enter = held_[c][0] > held_[c][1] ? 0 : 1;
      } else if (flow_to_[c] >= 0) {
        enter = 1 - flow_to_[c];
      } else {
        enter = std::min_element(requests[c].begin(), requests[c].end(), better_request)->end;
      }
      flow_to_[c] = 1 - enter;
    }
    std::vector<bool> entry_closed(2, false);
    if (flow_to_[c] >= 0) {
      const int to = flow_to_[c], from = 1 - to;
      // Against the flow: the chain's arcs pointing to the `from` end, its exit there and the
      // entry at the `to` end.
      for (std::size_t k = 0; k + 1 < corridor.nodes.size(); ++k) {
        const int lower = corridor.nodes[k], upper = corridor.nodes[k + 1];
        close_behind(to == 1 ? plant.arc_between(upper, lower) : plant.arc_between(lower, upper), c);
      }
      close_behind(corridor.ends[from].exit_arc, c);
      close_for(corridor.ends[to].entry_arc, everyone);
      entry_closed[to] = true;
      if (!occ.empty()) {
        if (held_[c][to] >= drain_after_) {
          close_for(corridor.ends[from].entry_arc, outside);
          entry_closed[from] = true;
        }
        no_stop_for(corridor.ends[to].outside, outside);
      }
    }
    for (int e = 0; e < 2; ++e) {
      held_[c][e] = entry_closed[e] && !at_end[e].empty() ? held_[c][e] + 1 : 0;
      if (!entry_closed[e] || occ.empty()) continue;
      int nearest = occ[0];  // the AGV inside nearest this end is the one in the way
      for (int i : occ)
        if (std::abs(map_.position(fleet[i].node) - map_.position(corridor.ends[e].inside)) <
            std::abs(map_.position(fleet[nearest].node) - map_.position(corridor.ends[e].inside)))
          nearest = i;
      for (const Request& r : at_end[e]) holder_ahead_[r.agv] = nearest;
    }
  }
}

}  // namespace agvroute
