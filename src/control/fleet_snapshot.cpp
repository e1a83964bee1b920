#include "control/fleet_snapshot.hpp"

#include "routing/candidates.hpp"

namespace agvroute {

FleetSnapshot::FleetSnapshot(const Plant& plant, const DistanceTable& distances, int period, int time,
                             std::vector<AgvStatus> agvs, std::vector<BlockedResource> blocked)
    : plant_(&plant), distances_(&distances), period_(period), time_(time), agvs_(std::move(agvs)),
      blocked_(std::move(blocked)),
      standing_(plant.num_nodes(), -1), next_(agvs_.size(), -1), path_(agvs_.size()), path_known_(agvs_.size()) {
  for (int i = 0; i < size(); ++i) standing_[agvs_[i].node] = i;
  for (int i = 0; i < size(); ++i) next_[i] = agvroute::preferred_next(plant, distances, agvs_[i].node, agvs_[i].goal);
}

const std::vector<int>& FleetSnapshot::preferred_path(int i) const {
  if (!path_known_[i]) {
    path_[i] = agvroute::preferred_path(*plant_, *distances_, agvs_[i].node, agvs_[i].goal);
    path_known_[i] = true;
  }
  return path_[i];
}

int FleetSnapshot::after_goal(int i) const {
  const AgvStatus& agv = agvs_[i];
  if (agv.next_goal >= 0) return distances_->to_station(agv.goal, agv.next_goal);
  return agv.after_dropoff >= 0 ? distances_->to_station(agv.goal, agv.after_dropoff) : 0;
}

}  // namespace agvroute
