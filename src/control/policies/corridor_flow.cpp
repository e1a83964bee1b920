#include "control/policies/corridor_flow.hpp"

#include <algorithm>
#include <cstdlib>
#include <tuple>

namespace agvroute {

void CorridorFlow::choose_flow(const FleetSnapshot& fleet, const TrafficDecisions& decisions, int c,
                               const std::vector<int>& occupants, const std::vector<CorridorRequest>& requests,
                               const std::vector<std::vector<CorridorRequest>>& at_end) {
  if (!occupants.empty()) {
    // When all AGVs inside want the same end, the flow goes there (nobody inside meets
    // anybody); otherwise it stays as it is, or follows the highest priority.
    int agreed = -2;
    for (int i : occupants)
      if (const int end = wanted_end(map_, fleet, i); end >= 0) agreed = agreed == -2 || agreed == end ? end : -1;
    if (agreed >= 0) {
      flow_to_[c] = agreed;
    } else if (flow_to_[c] < 0) {
      int leader = occupants[0];
      for (int i : occupants)
        if (decisions.rank[i] > decisions.rank[leader]) leader = i;
      const int end = wanted_end(map_, fleet, leader);
      flow_to_[c] = end >= 0 ? end : 1;
    }
    return;
  }
  if (requests.empty()) {
    flow_to_[c] = -1;
    return;
  }
  int enter = -1;
  if (at_end[0].empty() != at_end[1].empty()) {
    enter = at_end[0].empty() ? 1 : 0;
  } else if (at_start_[c][0] != at_start_[c][1]) {
    enter = at_start_[c][0] > at_start_[c][1] ? 0 : 1;
  } else if (flow_to_[c] >= 0) {
    enter = 1 - flow_to_[c];
  } else {
    auto nearer = [&](const CorridorRequest& a, const CorridorRequest& b) {
      return std::tuple(a.distance, -decisions.rank[a.agv], a.agv) < std::tuple(b.distance, -decisions.rank[b.agv], b.agv);
    };
    enter = std::min_element(requests.begin(), requests.end(), nearer)->end;
  }
  flow_to_[c] = 1 - enter;
}

std::vector<bool> CorridorFlow::close_against_flow(const FleetSnapshot& fleet, TrafficDecisions& decisions, int c,
                                                   bool occupied) {
  std::vector<bool> entry_closed(2, false);
  if (flow_to_[c] < 0) return entry_closed;
  const Plant& plant = fleet.plant();
  const CorridorMap::Corridor& corridor = map_.corridors()[c];
  const int to = flow_to_[c], from = 1 - to;
  auto inside = [&](int i) { return map_.corridor_of(fleet.agv(i).node) == c; };
  // Against the flow: for AGVs inside, shut for as long as they are in here; for the rest, for now.
  auto close_behind = [&](int arc) {
    for (int i = 0; i < fleet.size(); ++i)
      decisions.restrictions[i].closed_arcs.push_back({arc, inside(i) ? plant.num_nodes() : closed_arc_cost_});
  };
  // The chain's arcs pointing to the `from` end, its exit there and the entry at the `to` end.
  for (std::size_t k = 0; k + 1 < corridor.nodes.size(); ++k) {
    const int lower = corridor.nodes[k], upper = corridor.nodes[k + 1];
    close_behind(to == 1 ? plant.arc_between(upper, lower) : plant.arc_between(lower, upper));
  }
  close_behind(corridor.ends[from].exit_arc);
  for (int i = 0; i < fleet.size(); ++i)
    decisions.restrictions[i].closed_arcs.push_back({corridor.ends[to].entry_arc, closed_arc_cost_});
  entry_closed[to] = true;
  if (!occupied) return entry_closed;
  const bool drain = at_start_[c][to] >= drain_after_;  // waiting at the closed end: let the corridor empty
  for (int i = 0; i < fleet.size(); ++i) {
    if (inside(i)) continue;
    if (drain) decisions.restrictions[i].closed_arcs.push_back({corridor.ends[from].entry_arc, closed_arc_cost_});
    decisions.restrictions[i].no_stop.push_back(corridor.ends[to].outside);
  }
  entry_closed[from] = drain;
  return entry_closed;
}

bool CorridorFlow::may_flow(const Plant& plant, int c) {
  if (may_flow_[c] < 0)
    may_flow_[c] = only_ways_ || (map_.has_way_round(plant, c, 0) && map_.has_way_round(plant, c, 1));
  return may_flow_[c] == 1;
}

bool CorridorFlow::contested(const FleetSnapshot& fleet, const std::vector<int>& occupants,
                             const std::vector<std::vector<CorridorRequest>>& at_end) const {
  std::array<bool, 2> near = {false, false};  // somebody on the junction in front of the end, heading in
  for (int e = 0; e < 2; ++e)
    for (const CorridorRequest& r : at_end[e]) near[e] = near[e] || r.distance <= 1;
  if (occupants.empty()) return near[0] && near[1];
  std::array<bool, 2> wanted = {false, false};
  for (int i : occupants)
    if (const int end = wanted_end(map_, fleet, i); end >= 0) wanted[end] = true;
  return (wanted[0] && wanted[1]) || (wanted[0] && near[0]) || (wanted[1] && near[1]);
}

void CorridorFlow::apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) {
  const bool new_period = fleet.period() != counted_period_;
  counted_period_ = fleet.period();
  if (new_period) at_start_ = held_;
  const CorridorDemand demand = corridor_demand(map_, fleet, horizon_);
  for (int c = 0; c < static_cast<int>(map_.corridors().size()); ++c) {
    const CorridorMap::Corridor& corridor = map_.corridors()[c];
    if (corridor.ends.size() != 2) continue;
    const std::vector<int>& occupants = demand.occupants[c];
    std::vector<std::vector<CorridorRequest>> at_end(2);
    if ((!occupants.empty() || !demand.requests[c].empty()) && !may_flow(fleet.plant(), c)) continue;
    for (const CorridorRequest& r : demand.requests[c]) at_end[r.end].push_back(r);
    if (contested_memory_ > 0) {
      // Contested in contests_ periods, each at most kRecontest after the one before: the flow
      // starts; it lasts at least contested_memory_ periods past the last contest.
      if (last_contest_[c] != fleet.period() && contested(fleet, occupants, at_end)) {
        streak_[c] = last_contest_[c] >= 0 && fleet.period() - last_contest_[c] <= kRecontest ? streak_[c] + 1 : 1;
        const bool again = streak_[c] >= contests_;
        if (again || fleet.period() <= contested_until_[c]) contested_until_[c] = fleet.period() + contested_memory_;
        last_contest_[c] = fleet.period();
      }
      // A flow under way lasts while the corridor is in use.
      if (fleet.period() > contested_until_[c] && flow_to_[c] >= 0 &&
          (!occupants.empty() || !demand.requests[c].empty()))
        contested_until_[c] = fleet.period();
      if (fleet.period() > contested_until_[c]) {
        flow_to_[c] = -1;
        if (new_period) held_[c] = {0, 0};
        continue;
      }
    }
    choose_flow(fleet, decisions, c, occupants, demand.requests[c], at_end);
    const std::vector<bool> entry_closed = close_against_flow(fleet, decisions, c, !occupants.empty());
    for (int e = 0; e < 2; ++e) {
      if (new_period) held_[c][e] = entry_closed[e] && !at_end[e].empty() ? held_[c][e] + 1 : 0;
      if (!entry_closed[e] || occupants.empty()) continue;
      int nearest = occupants[0];  // the AGV inside nearest this end is the one in the way
      const int end_position = map_.position(corridor.ends[e].inside);
      for (int i : occupants)
        if (std::abs(map_.position(fleet.agv(i).node) - end_position) <
            std::abs(map_.position(fleet.agv(nearest).node) - end_position))
          nearest = i;
      for (const CorridorRequest& r : at_end[e]) decisions.holder_ahead[r.agv] = nearest;
    }
  }
}

}  // namespace agvroute
