#pragma once
// Parking idle AGVs (issue 13): an AGV without a task goes to a parking place instead of
// standing where its last task ended (a station the next task needs, a junction, a single
// lane), as fleet managers park idle vehicles (openTCS, user's guide, "Default parking
// strategy": an idle vehicle is sent to a free park position, the nearest first).
//
// Places (ParkingMode):
//   marked     the plant's nodes marked "parking" (openTCS PARK_POSITION points are imported
//              so); a plant without any parks nobody (the default, so results on unmarked
//              plants are unchanged);
//   automatic  the marked nodes if there are any, else every node that is not a station and
//              whose removal leaves the other nodes of its strongly connected part strongly
//              connected: an AGV parked there blocks nobody's only way (found once, at start,
//              with one strong-components pass per node);
//   off        nobody parks.
// Each period, every idle, working AGV that is not on a place heads for one: the place it
// chose last period while that is still free, else the nearest free one (breadth-first over
// the roads, ties in arc order), AGVs in index order. A place is free when nobody stands on it
// and no AGV before it chose it. In the period's problem such an AGV has the place as its
// goal and the small weight CandidateOptions::parking_weight, so any progress of an AGV with a
// task outweighs its detour; once there it is idle again and steps aside when in the way.
#include <vector>

#include "control/fleet_snapshot.hpp"
#include "control/traffic_policy.hpp"
#include "routing/candidates.hpp"

namespace agvroute {

// The parking places of `plant` under `mode` (node indices, ascending).
std::vector<int> parking_places(const Plant& plant, ParkingMode mode);

class Parking {
 public:
  void start(const Plant& plant, int agvs, ParkingMode mode);
  bool any() const { return !places_.empty(); }
  const std::vector<int>& places() const { return places_; }
  // Gives the idle AGVs that are not on a place their place as goal (AgvPlanState::parking).
  void assign(const FleetSnapshot& fleet, std::vector<AgvPlanState>& states);

 private:
  int nearest_free(const FleetSnapshot& fleet, int from, const std::vector<bool>& taken) const;

  const Plant* plant_ = nullptr;
  std::vector<int> places_;
  std::vector<bool> is_place_;
  std::vector<int> target_;  // per AGV: the place it chose last period, or -1
};

}  // namespace agvroute
