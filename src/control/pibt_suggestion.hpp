#pragma once
// PIBT's plan for the period, offered to the optimisation as one more candidate route per AGV
// (routing/candidates.hpp, AgvPlanState::suggested). PIBT (Okumura et al., AIJ 2022; our
// control/pibt.hpp) plans the period step by step from the snapshot; each AGV's path, going
// on past a pick-up, and past the drop-off to the reserved next pick-up where the routes go
// there too (AgvStatus::after_dropoff), cut where it reaches the last of them, joins its
// candidates. The paths are those PIBT's own run would take from the snapshot: its priorities
// (steps since each goal changed) and its per-step tie-breaks follow the fleet's clock, not the
// look-ahead, which runs on a copy. Where the restrictions leave PIBT's paths
// whole, PIBT's joint plan is a feasible assignment of the period's problem, so an exact
// solver's plan is never worse than PIBT's by the period's objective.
#include <vector>

#include "control/controller.hpp"
#include "control/pibt.hpp"

namespace agvroute {

class PibtSuggestion {
 public:
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup);
  // Per AGV: node indices, its node first, then one per step (a repeat is a wait); a path ends
  // where the AGV reaches its drop-off, or the reserved next pick-up past it.
  std::vector<std::vector<int>> paths(const FleetSnapshot& fleet, int steps);

 private:
  PibtController pibt_;  // PIBT's state at step time_ (the snapshot's, once paths() ran)
  int time_ = 0;
  std::vector<int> goals_;  // the goals at the last snapshot
};

}  // namespace agvroute
