#include "control/jam_rescue.hpp"

#include <algorithm>

#include "control/seed_streams.hpp"
#include "util/rng.hpp"

namespace agvroute {

void JamRescue::start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) {
  pibt_.start(plant, distances, setup);
  distances_ = &distances;
  after_ = setup.traffic.rescue_after;
  seed_ = derive_seed(setup.seed, seed_stream::jam_rescue);
  hold_ = setup.traffic.rescue_hold;
  no_progress_ = setup.traffic.rescue_no_progress;
  held_until_.assign(setup.agvs, -1);
  leader_ = -1;
}

bool JamRescue::apply(const FleetSnapshot& fleet, PlannedMoves& moves) {
  if (after_ <= 0) return false;
  const int n = fleet.size(), period = fleet.period();
  std::vector<bool> led(n, false);
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const AgvStatus& agv = fleet.agv(i);
    // A broken-down AGV stands because it must (control/faults.hpp), not because it is stuck.
    // Stuck: it has stood, or moved without getting closer (a livelock), too long.
    const bool stuck = agv.stall_periods >= after_ || (no_progress_ > 0 && agv.no_progress_periods >= no_progress_);
    if (agv.goal >= 0 && agv.broken_steps == 0 && stuck) held_until_[i] = period + hold_;
    led[i] = agv.goal >= 0 && held_until_[i] >= period;
    any = any || led[i];
  }
  if (!any) {
    leader_ = -1;
    return false;
  }

  std::vector<int> at(n), goals(n), after_goal(n), first(n);
  std::vector<double> bonus(n, 0);
  std::vector<bool> on_plan(n);
  Rng order(derive_seed(seed_, static_cast<std::uint64_t>(period)));
  for (int i = 0; i < n; ++i) {
    const AgvStatus& agv = fleet.agv(i);
    at[i] = agv.node;
    goals[i] = agv.goal;
    after_goal[i] = agv.next_goal >= 0 ? agv.next_goal : agv.after_dropoff;  // where the routes go on to
    on_plan[i] = !led[i];
    // Above any other agent's priority (PIBT's is steps since the goal changed), in an order
    // drawn afresh every period: where the first cannot move (the far end of a dead end),
    // another gets to go first in a later period.
    if (led[i]) bonus[i] = 1e9 * (1 + order.uniform());
  }
  pibt_.observe_faults(fleet);  // broken-down AGVs stay, blocked nodes and segments are not entered
  // The led AGVs in the period's order, for the choice of who leads each step.
  std::vector<int> led_order;
  for (int i = 0; i < n; ++i)
    if (led[i]) led_order.push_back(i);
  std::sort(led_order.begin(), led_order.end(), [&](int a, int b) { return bonus[a] > bonus[b]; });
  std::vector<std::vector<int>> nodes(n);
  const int steps = moves.steps();
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) first[i] = on_plan[i] ? moves.nodes[i][k] : -1;
    const std::vector<int> next = lead_step(at, goals, first, bonus, led_order);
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

std::vector<int> JamRescue::lead_step(const std::vector<int>& at, const std::vector<int>& goals,
                                     const std::vector<int>& first, const std::vector<double>& bonus,
                                     const std::vector<int>& led_order) {
  // The first led AGV that this step can bring one arc closer to its goal goes first: the
  // last step's leader if it is still led and still after the same goal, then the others in
  // the period's order. In a dead end the first in the order often cannot: the AGV at the tip
  // must come out before those behind it can go in, and whoever is planned before it fixes it
  // in place; and once it is on its way out, it must keep the lead, or the next one in the
  // order pushes it back in (docs/deadlocks.md).
  if (leader_search_) {
    const DistanceTable& d = *distances_;
    const bool keeps = leader_ >= 0 && goals[leader_] == leader_goal_ &&
                       std::find(led_order.begin(), led_order.end(), leader_) != led_order.end();
    std::vector<int> candidates;
    if (keeps) candidates.push_back(leader_);
    for (int i : led_order)
      if (!keeps || i != leader_) candidates.push_back(i);
    for (int leader : candidates) {
      if (goals[leader] < 0) continue;
      PibtController trial = pibt_;
      std::vector<double> lifted = bonus;
      lifted[leader] = 4e9;  // above every led AGV (1e9 to 2e9)
      std::vector<int> next = trial.step(at, goals, {&first, &lifted});
      if (d.to_station(next[leader], goals[leader]) < d.to_station(at[leader], goals[leader])) {
        pibt_ = std::move(trial);
        leader_ = leader;
        leader_goal_ = goals[leader];
        return next;
      }
    }
    leader_ = -1;
  }
  return pibt_.step(at, goals, {&first, &bonus});
}

}  // namespace agvroute
