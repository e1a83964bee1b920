#pragma once
// Whether an AGV is getting anywhere: the periods since it last came closer to its goal than it
// had been before on its way there. A stall (AgvStatus::stall_periods) counts periods without a
// move; this also counts an AGV that moves but goes round in circles or back and forth (a
// livelock), which a stall count never sees. The jam rescue (control/jam_rescue.hpp) leads an AGV
// that has not progressed for TrafficPolicyOptions::rescue_no_progress periods, as it leads one
// that has stood for rescue_after. The measure of progress is PIBT's (Okumura et al., AIJ 2022):
// the distance to the goal, here its best value since the goal was set.
#include "plant/plant.hpp"

namespace agvroute {

class ProgressWatch {
 public:
  // At the end of a period: the AGV's goal (-1: none) and its distance to it. Returns the
  // periods since its distance last fell below its best since this goal was set (0 while idle,
  // and in the period a new goal is set).
  int update(int goal, int distance) {
    if (goal < 0) {
      goal_ = -1;
      periods_ = 0;
    } else if (goal != goal_) {
      goal_ = goal;
      best_ = distance;
      periods_ = 0;
    } else if (distance < best_) {
      best_ = distance;
      periods_ = 0;
    } else {
      ++periods_;
    }
    return periods_;
  }
  // The same, for an AGV on `node` (node indices).
  int update(const DistanceTable& distances, int node, int goal) {
    return update(goal, goal < 0 ? 0 : distances.distance(node, goal));
  }
  int periods() const { return periods_; }

 private:
  int goal_ = -1, best_ = 0, periods_ = 0;
};

}  // namespace agvroute
