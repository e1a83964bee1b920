#include "control/jam_rescue.hpp"

#include "control/seed_streams.hpp"
#include "util/rng.hpp"

namespace agvroute {

void JamRescue::start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) {
  pibt_.start(plant, distances, setup);
  after_ = setup.traffic.rescue_after;
  seed_ = derive_seed(setup.seed, seed_stream::jam_rescue);
  hold_ = setup.traffic.rescue_hold;
  held_until_.assign(setup.agvs, -1);
}

bool JamRescue::apply(const FleetSnapshot& fleet, PlannedMoves& moves) {
  if (after_ <= 0) return false;
  const int n = fleet.size(), period = fleet.period();
  std::vector<bool> led(n, false);
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const AgvStatus& agv = fleet.agv(i);
    // A broken-down AGV stands because it must (control/faults.hpp), not because it is stuck.
    if (agv.goal >= 0 && agv.broken_steps == 0 && agv.stall_periods >= after_) held_until_[i] = period + hold_;
    led[i] = agv.goal >= 0 && held_until_[i] >= period;
    any = any || led[i];
  }
  if (!any) return false;

  std::vector<int> at(n), goals(n), after_goal(n), first(n);
  std::vector<double> bonus(n, 0);
  std::vector<bool> on_plan(n);
  Rng order(derive_seed(seed_, static_cast<std::uint64_t>(period)));
  for (int i = 0; i < n; ++i) {
    const AgvStatus& agv = fleet.agv(i);
    at[i] = agv.node;
    goals[i] = agv.goal;
    after_goal[i] = agv.next_goal;
    on_plan[i] = !led[i];
    // Above any other agent's priority (PIBT's is steps since the goal changed), in an order
    // drawn afresh every period: where the first cannot move (the far end of a dead end),
    // another gets to go first in a later period.
    if (led[i]) bonus[i] = 1e9 * (1 + order.uniform());
  }
  pibt_.observe_faults(fleet);  // broken-down AGVs stay, blocked nodes and segments are not entered
  std::vector<std::vector<int>> nodes(n);
  const int steps = moves.steps();
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) first[i] = on_plan[i] ? moves.nodes[i][k] : -1;
    const std::vector<int> next = pibt_.step(at, goals, {&first, &bonus});
    for (int i = 0; i < n; ++i) {
      if (next[i] != first[i]) on_plan[i] = false;
      nodes[i].push_back(next[i]);
      at[i] = next[i];
      if (goals[i] >= 0 && at[i] == goals[i]) {
        goals[i] = after_goal[i];
        after_goal[i] = -1;
      }
    }
  }
  moves.nodes = std::move(nodes);
  return true;
}

}  // namespace agvroute
