#pragma once
// The way out of a jam, the last stage of the period controller (control/period_controller.hpp)
// under the deadlock-aware objective. Where nothing is stuck, the optimisation's plan is
// executed as it is. When some AGV with a task has not moved for `rescue_after` periods, or has
// not come closer to its goal for `rescue_no_progress` (it moves, but back and forth or round in
// circles: a livelock; control/progress_watch.hpp), the period is planned step by step by PIBT
// (control/pibt.hpp; Okumura et al., AIJ 2022) over the whole fleet, with
//   - the stuck AGVs (and, for `rescue_hold` periods after, the AGVs that were stuck) first in
//     priority, above everybody else, in an order drawn afresh every period, so each step the
//     first of them takes its best move and pushes whoever stands in the way (priority
//     inheritance, with backtracking), and every stuck AGV is first again and again; each step
//     the first of them that the step can bring closer to its goal leads, the last step's
//     leader first while it is led and after the same goal (in a dead end the one at the tip
//     must come out, all the way, before the others can go in);
//   - every other AGV trying the optimisation's planned node first, so it keeps the optimiser's
//     plan unless it is pushed aside; once pushed off its plan it follows PIBT for the period.
// The result is collision-free by PIBT's construction (our occupancy model, control/checker.hpp).
// docs/deadlocks.md says why this cannot stay stuck where PIBT's condition holds, and where it ends.
#include <cstdint>
#include <vector>

#include "control/controller.hpp"
#include "control/pibt.hpp"

namespace agvroute {

class JamRescue {
 public:
  void start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup);
  // Replaces `moves` (the optimisation's plan) by the rescue's when some AGV is stuck or still
  // held; returns whether it did.
  bool apply(const FleetSnapshot& fleet, PlannedMoves& moves);
  // Whether each step is led by the first led AGV that step can bring closer to its goal (on,
  // the default) or simply by the first in the period's order (off: for the tests).
  void set_leader_search(bool on) { leader_search_ = on; }

 private:
  std::vector<int> lead_step(const std::vector<int>& at, const std::vector<int>& goals, const std::vector<int>& first,
                             const std::vector<double>& bonus, const std::vector<int>& led_order);

  PibtController pibt_;
  const DistanceTable* distances_ = nullptr;
  bool leader_search_ = true;
  int leader_ = -1, leader_goal_ = -1;  // the AGV that led the last rescued step, and its goal then
  int after_ = 0, hold_ = 0, no_progress_ = 0;
  std::uint64_t seed_ = 0;
  std::vector<int> held_until_;  // last period AGV i is led as stuck, or -1
};

}  // namespace agvroute
