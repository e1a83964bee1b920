#include "control/pibt.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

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
}

PlannedMoves PibtController::plan(const FleetSnapshot& fleet) {
  std::vector<int> at(fleet.size()), goals(fleet.size());
  for (int i = 0; i < fleet.size(); ++i) {
    at[i] = fleet.agv(i).node;
    goals[i] = fleet.agv(i).goal;
  }
  PlannedMoves moves;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<int> next = step(at, goals);
  moves.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  for (int v : next) moves.nodes.push_back({v});
  return moves;
}

std::vector<int> PibtController::step(const std::vector<int>& at, const std::vector<int>& goals) {
  const int n = static_cast<int>(at.size());
  at_ = &at;
  goals_ = &goals;
  for (int i = 0; i < n; ++i) {
    if (goals[i] != last_goal_[i]) elapsed_[i] = 0;
    last_goal_[i] = goals[i];
  }
  next_.assign(n, -1);
  standing_now_.assign(plant_->num_nodes(), -1);
  taken_next_.assign(plant_->num_nodes(), -1);
  for (int i = 0; i < n; ++i) standing_now_[at[i]] = i;
  // Ties between equally good nodes are broken by a value drawn per node and step.
  Rng rng(derive_seed(seed_, kNodeTiesBase + steps_++));
  node_tie_.resize(plant_->num_nodes());
  for (auto& value : node_tie_) value = rng();

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double pa = elapsed_[a] + tie_breaker_[a], pb = elapsed_[b] + tie_breaker_[b];
    return pa != pb ? pa > pb : a < b;
  });
  for (int i : order)
    if (next_[i] < 0) plan_agent(i, -1);
  for (int i = 0; i < n; ++i) ++elapsed_[i];
  return next_;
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
  for (int v : choices) {
    if (taken_next_[v] >= 0) continue;
    if (pusher >= 0 && v == (*at_)[pusher]) continue;  // would swap with the pusher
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
