#include "control/pibt_suggestion.hpp"

namespace agvroute {

void PibtSuggestion::start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) {
  pibt_.start(plant, distances, setup);
  time_ = 0;
  goals_.clear();
}

std::vector<std::vector<int>> PibtSuggestion::paths(const FleetSnapshot& fleet, int steps) {
  const int n = fleet.size();
  std::vector<int> at(n), goals(n), after_goal(n);
  std::vector<std::vector<int>> paths(n);
  std::vector<bool> arrived(n, false);
  for (int i = 0; i < n; ++i) {
    at[i] = fleet.agv(i).node;
    goals[i] = fleet.agv(i).goal;
    after_goal[i] = fleet.agv(i).next_goal >= 0 ? fleet.agv(i).next_goal : fleet.agv(i).after_dropoff;
    paths[i].push_back(at[i]);
  }
  // PIBT's own run would have planned every step since the last snapshot: its priorities and
  // tie-breaks move on by those steps (with the goals seen then), the look-ahead runs on a copy.
  for (; time_ < fleet.time(); ++time_) pibt_.skip_step(goals_.empty() ? goals : goals_);
  goals_ = goals;
  PibtController ahead = pibt_;
  ahead.observe_faults(fleet);
  for (int k = 0; k < steps; ++k) {
    const std::vector<int> next = ahead.step(at, goals);
    for (int i = 0; i < n; ++i) {
      at[i] = next[i];
      if (!arrived[i]) paths[i].push_back(at[i]);
      if (goals[i] >= 0 && at[i] == goals[i]) {
        arrived[i] = after_goal[i] < 0;  // it goes on where the routes do: pick-up, drop-off, reserved pick-up
        goals[i] = after_goal[i];
        after_goal[i] = -1;
      }
    }
  }
  return paths;
}

}  // namespace agvroute
