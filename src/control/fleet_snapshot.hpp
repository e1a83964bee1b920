#pragma once
// What a controller knows of the fleet at the start of a period: each AGV's node, task state
// and how long it has waited, the plant and the time. The world (control/simulator.hpp, or a
// real fleet) makes one per period; the facts every traffic policy needs (who stands where,
// each AGV's preferred next node and path) are derived here once and shared.
#include <cstdint>
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

struct AgvStatus {
  int node = 0;          // node index
  int goal = -1;         // node index of the current goal (pick-up, then drop-off), -1 when idle
  int next_goal = -1;    // the drop-off while heading for the pick-up, else -1
  int after_dropoff = -1;  // loaded, with its next task reserved: that task's pick-up, else -1
  bool loaded = false;   // between pick-up and drop-off
  int stall_periods = 0; // consecutive periods with a task and no move
  int no_progress_periods = 0;  // periods since it last came closer to its goal (control/progress_watch.hpp)
  int broken_steps = 0;  // broken down: steps until it is repaired (0: working)
};

// A node (segment < 0) or road segment (node < 0) that cannot be used for `steps` more steps.
struct BlockedResource {
  int node = -1, segment = -1;
  int steps = 0;
};

class FleetSnapshot {
 public:
  FleetSnapshot(const Plant& plant, const DistanceTable& distances, int period, int time,
                std::vector<AgvStatus> agvs, std::vector<BlockedResource> blocked = {});

  const Plant& plant() const { return *plant_; }
  const DistanceTable& distances() const { return *distances_; }
  int period() const { return period_; }
  int time() const { return time_; }  // steps since the start
  int size() const { return static_cast<int>(agvs_.size()); }
  const AgvStatus& agv(int i) const { return agvs_[i]; }
  const std::vector<AgvStatus>& agvs() const { return agvs_; }
  // What is blocked now (faults: control/faults.hpp), with how long it stays blocked.
  const std::vector<BlockedResource>& blocked() const { return blocked_; }

  // The AGV standing on `node`, or -1.
  int standing(int node) const { return standing_[node]; }
  // The out-neighbour AGV i would take first towards its goal (routing/candidates.hpp,
  // preferred_next), or -1 when idle or there.
  int preferred_next(int i) const { return next_[i]; }
  // Its whole path by preferred_next, its node included (computed on first use).
  const std::vector<int>& preferred_path(int i) const;
  // Distance left once the goal is reached: pick-up -> drop-off while heading for the pick-up;
  // drop-off -> the reserved next pick-up while loaded with a next task reserved.
  int after_goal(int i) const;

 private:
  const Plant* plant_;
  const DistanceTable* distances_;
  int period_, time_;
  std::vector<AgvStatus> agvs_;
  std::vector<BlockedResource> blocked_;
  std::vector<int> standing_, next_;
  mutable std::vector<std::vector<int>> path_;
  mutable std::vector<bool> path_known_;
};

}  // namespace agvroute
