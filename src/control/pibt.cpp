#include "control/pibt.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "control/fault_traps.hpp"
#include "control/seed_streams.hpp"
#include "util/rng.hpp"

namespace agvroute {

namespace {
// PIBT's own streams, derived from the controller's seed.
constexpr std::uint64_t kAgentTies = 0x9b17;
constexpr std::uint64_t kNodeTiesBase = 0x9b170000;  // + step
}  // namespace

void PibtController::start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) {
  plant_ = &plant;
  distances_ = &distances;
  seed_ = derive_seed(setup.seed, seed_stream::pibt);
  steps_ = 0;
  elapsed_.assign(setup.agvs, 0);
  last_goal_.assign(setup.agvs, -2);
  tie_breaker_.clear();
  Rng rng(derive_seed(seed_, kAgentTies));
  for (int i = 0; i < setup.agvs; ++i) tie_breaker_.push_back(rng.uniform());
  keep_out_of_traps_ = setup.traffic.fault_traps;
}

void PibtController::observe_faults(const FleetSnapshot& fleet) {
  frozen_.assign(fleet.size(), false);
  for (int i = 0; i < fleet.size(); ++i) frozen_[i] = fleet.agv(i).broken_steps > 0;
  blocked_node_.assign(plant_->num_nodes(), false);
  blocked_segment_.assign(plant_->num_segments(), false);
  for (const BlockedResource& b : fleet.blocked()) {
    if (b.node >= 0) blocked_node_[b.node] = true;
    if (b.segment >= 0) blocked_segment_[b.segment] = true;
  }
  trapped_.clear();
  frozen_at_.clear();
  for (int i = 0; i < fleet.size(); ++i)
    if (frozen_[i]) frozen_at_.push_back(fleet.agv(i).node);
  if (keep_out_of_traps_) trapped_ = fault_traps(fleet).trapped;
}

bool PibtController::reachable_past_faults(int from, int goal) const {
  std::vector<bool> seen(plant_->num_nodes(), false);
  std::vector<int> todo{from};
  seen[from] = true;
  auto closed = [&](int v) { return trapped_[v] || blocked_node_[v] || std::find(frozen_at_.begin(), frozen_at_.end(), v) != frozen_at_.end(); };
  while (!todo.empty() && !seen[goal]) {
    const int v = todo.back();
    todo.pop_back();
    for (int a : plant_->out_arcs(v))
      if (const int w = plant_->arc(a).to; !seen[w] && !closed(w) && !blocked_segment_[plant_->arc(a).segment]) {
        seen[w] = true;
        todo.push_back(w);
      }
  }
  return seen[goal];
}

PlannedMoves PibtController::plan(const FleetSnapshot& fleet) {
  std::vector<int> at(fleet.size()), goals(fleet.size());
  for (int i = 0; i < fleet.size(); ++i) {
    at[i] = fleet.agv(i).node;
    goals[i] = fleet.agv(i).goal;
  }
  observe_faults(fleet);
  // An agent that cannot reach its goal while the faults last (it lies in a trap or behind a
  // broken-down AGV) behaves as one without a task: it stays unless pushed, so it does not queue
  // up towards the obstacle and plug the roads of the others, and it comes last in priority, so
  // whoever can reach its goal pushes it out of the way.
  std::vector<double> demoted(fleet.size(), 0);
  bool any_demoted = false;
  if (!trapped_.empty())
    for (int i = 0; i < fleet.size(); ++i)
      if (goals[i] >= 0 && !frozen_[i] && !trapped_[at[i]] && !reachable_past_faults(at[i], goals[i])) {
        goals[i] = -1;
        demoted[i] = -1e9;
        any_demoted = true;
      }
  PlannedMoves moves;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<int> next = step(at, goals, {nullptr, any_demoted ? &demoted : nullptr});
  moves.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  for (int v : next) moves.nodes.push_back({v});
  return moves;
}

std::vector<int> PibtController::step(const std::vector<int>& at, const std::vector<int>& goals,
                                     const PibtHints& hints) {
  const int n = static_cast<int>(at.size());
  at_ = &at;
  goals_ = &goals;
  hints_ = hints;
  observe_goals(goals);
  next_.assign(n, -1);
  standing_now_.assign(plant_->num_nodes(), -1);
  taken_next_.assign(plant_->num_nodes(), -1);
  for (int i = 0; i < n; ++i) standing_now_[at[i]] = i;
  for (int i = 0; i < n; ++i)
    if (i < static_cast<int>(frozen_.size()) && frozen_[i]) {
      next_[i] = at[i];
      taken_next_[at[i]] = i;
    }
  // Ties between equally good nodes are broken by a value drawn per node and step.
  Rng rng(derive_seed(seed_, kNodeTiesBase + steps_++));
  node_tie_.resize(plant_->num_nodes());
  for (auto& value : node_tie_) value = rng();

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto bonus = [&](int a) { return hints.priority_bonus ? (*hints.priority_bonus)[a] : 0.0; };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double pa = elapsed_[a] + tie_breaker_[a] + bonus(a), pb = elapsed_[b] + tie_breaker_[b] + bonus(b);
    return pa != pb ? pa > pb : a < b;
  });
  for (int i : order)
    if (next_[i] < 0) plan_agent(i, -1);
  for (int i = 0; i < n; ++i) ++elapsed_[i];
  return next_;
}

void PibtController::observe_goals(const std::vector<int>& goals) {
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (goals[i] != last_goal_[i]) elapsed_[i] = 0;
    last_goal_[i] = goals[i];
  }
}

void PibtController::skip_step(const std::vector<int>& goals) {
  observe_goals(goals);
  ++steps_;
  for (long& e : elapsed_) ++e;
}

bool PibtController::plan_agent(int agent, int pusher) {
  const int here = (*at_)[agent];
  const int goal = (*goals_)[agent];
  std::vector<int> choices{here};
  for (int a : plant_->out_arcs(here)) choices.push_back(plant_->arc(a).to);
  // An agent without a task would rather stay; one with a task heads for its goal.
  auto cost = [&](int v) { return goal < 0 ? (v == here ? 0 : 1) : distances_->to_station(v, goal); };
  std::sort(choices.begin(), choices.end(), [&](int u, int v) {
    return cost(u) != cost(v) ? cost(u) < cost(v) : node_tie_[u] < node_tie_[v];
  });
  if (hints_.first_choice) {
    const int first = (*hints_.first_choice)[agent];
    if (auto it = std::find(choices.begin(), choices.end(), first); it != choices.end())
      std::rotate(choices.begin(), it, it + 1);
  }
  for (int v : choices) {
    if (taken_next_[v] >= 0) continue;
    if (v != here && !blocked_node_.empty() &&
        (blocked_node_[v] || blocked_segment_[plant_->arc(plant_->arc_between(here, v)).segment]))
      continue;
    if (pusher >= 0 && v == (*at_)[pusher]) continue;  // would swap with the pusher
    // Never into a node the faults cut off from the rest of the plant (control/fault_traps.hpp).
    if (!trapped_.empty() && trapped_[v] && !trapped_[here]) continue;
    taken_next_[v] = agent;
    next_[agent] = v;
    const int standing = standing_now_[v];
    if (standing >= 0 && standing != agent && next_[standing] < 0 && !plan_agent(standing, agent)) continue;
    return true;
  }
  next_[agent] = here;
  taken_next_[here] = agent;
  return false;
}

}  // namespace agvroute
