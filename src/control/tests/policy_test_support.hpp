#pragma once
// Small fleets for the traffic policies' tests, written by node ids.
#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

#include "control/fleet_snapshot.hpp"
#include "control/traffic_policy.hpp"
#include "plant/plant.hpp"
#include "routing/candidates.hpp"

namespace agvroute::testing {

inline Plant repo_plant(const char* file) {
  return Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants" / file);
}

inline bool contains(const std::vector<int>& values, int value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

// AGVs given as {node id, goal id (-1: idle)}, optionally with a drop-off id after the goal.
struct AgvAt {
  int node, goal = -1, next_goal = -1;
};
inline FleetSnapshot fleet_of(const Plant& plant, const DistanceTable& distances, const std::vector<AgvAt>& agvs,
                              int period = 0) {
  std::vector<AgvStatus> status;
  for (const AgvAt& a : agvs) {
    AgvStatus& s = status.emplace_back();
    s.node = plant.index_of(a.node);
    s.goal = a.goal >= 0 ? plant.index_of(a.goal) : -1;
    s.next_goal = a.next_goal >= 0 ? plant.index_of(a.next_goal) : -1;
  }
  return FleetSnapshot(plant, distances, period, 0, std::move(status));
}

// Whether the restrictions close `arc`, and at what surcharge (-1: open).
inline long surcharge_of(const RouteRestrictions& r, int arc) {
  long worst = -1;
  for (const auto& c : r.closed_arcs)
    if (c.arc == arc) worst = std::max(worst, c.surcharge);
  return worst;
}
inline bool closes(const RouteRestrictions& r, int arc) { return surcharge_of(r, arc) >= 0; }

// The problem builder's input for a fleet and the policies' decisions.
inline std::vector<AgvPlanState> plan_states(const FleetSnapshot& fleet, const TrafficDecisions& decisions) {
  std::vector<AgvPlanState> states(fleet.size());
  for (int i = 0; i < fleet.size(); ++i) {
    states[i].node = fleet.agv(i).node;
    states[i].goal = fleet.agv(i).goal;
    states[i].next_goal = fleet.agv(i).next_goal;
    states[i].after_goal = fleet.after_goal(i);
    states[i].rank = decisions.rank[i];
    states[i].restrictions = decisions.restrictions[i];
  }
  return states;
}

}  // namespace agvroute::testing
