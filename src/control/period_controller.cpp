#include "control/period_controller.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include <fmt/format.h>

#include "control/component_fallback.hpp"
#include "control/policies/congestion_pricing.hpp"
#include "control/policies/corridor_flow.hpp"
#include "control/policies/dead_end_stack.hpp"
#include "control/policies/fault_obstacles.hpp"
#include "control/policies/yield_rule.hpp"
#include "control/seed_streams.hpp"
#include "solvers/greedy.hpp"
#include "util/files.hpp"
#include "util/rng.hpp"

namespace agvroute {

PeriodController::PeriodController(std::unique_ptr<Solver> solver) : solver_(std::move(solver)) {}

std::string PeriodController::objective() const {
  return setup_.candidates.objective == Objective::paper ? "paper" : "deadlock-aware";
}

int PeriodController::default_max_waits() const {
  for (const SolverInfo& info : solver_registry())
    if (info.name == solver_->name()) return info.max_waits;
  return 0;  // a solver from outside the registry (tests): prefixes only
}

void PeriodController::start(const Plant& plant, const DistanceTable& distances, const ControllerSetup& setup) {
  plant_ = &plant;
  plan_period_ = -1;
  replan_ = 0;
  distances_ = &distances;
  setup_ = setup;
  setup_.candidates.max_waits = effective_max_waits(setup.candidates, *this);
  const int n = setup.agvs, horizon = setup.candidates.horizon;
  goal_since_.assign(n, 0);
  last_goal_.assign(n, -2);
  tie_.assign(n, 0);
  Rng rng(derive_seed(setup.seed, seed_stream::priority_ties));
  for (auto& value : tie_) value = rng();
  // The traffic policies, in the order they run: a later one sees what the earlier decided.
  policies_.clear();
  parking_ = Parking();
  corridors_.reset();
  rescue_.reset();
  suggestion_.reset();
  if (setup.candidates.objective != Objective::deadlock_aware) return;
  policies_.push_back(std::make_unique<FaultObstacles>(setup.traffic.fault_traps));  // nothing to do on a fault-free floor
  const TrafficPolicyOptions& traffic = setup.traffic;
  if (traffic.rescue_after > 0) rescue_.emplace().start(plant, distances, setup);
  if (traffic.pibt_candidates) suggestion_.emplace().start(plant, distances, setup);
  parking_.start(plant, n, traffic.parking);
  const long closed_arc_cost = traffic.closed_arc_cost > 0 ? traffic.closed_arc_cost : 2 * horizon;
  if (traffic.traffic_blocks) {
    corridors_.emplace(plant);
    policies_.push_back(std::make_unique<DeadEndStack>(*corridors_, horizon, closed_arc_cost, traffic.dead_end_stack));
    if (traffic.corridor_flow)
      policies_.push_back(std::make_unique<CorridorFlow>(*corridors_, horizon, closed_arc_cost, traffic.drain_after,
                                                       traffic.corridor_flow_contested ? traffic.corridor_flow_memory : 0,
                                                       traffic.corridor_flow_contests, traffic.corridor_flow_only_ways));
  }
  if (congestion_prices_run(traffic.congestion_price, setup.candidates.objective,
                            effective_route_search(setup.candidates.route_search, n, plant.num_nodes())))
    policies_.push_back(std::make_unique<CongestionPricing>(
        plant, traffic.congestion_price, traffic.congestion_lookahead > 0 ? traffic.congestion_lookahead : horizon,
        traffic.congestion_cap, traffic.congestion_steerable_only));
  if (traffic.sidings)
    policies_.push_back(
        std::make_unique<YieldRule>(n, horizon, corridors_ ? &*corridors_ : nullptr, traffic.yield_periods));
}

std::vector<double> PeriodController::priority_ranks(const FleetSnapshot& fleet) {
  const int n = fleet.size();
  for (int i = 0; i < n; ++i) {
    if (fleet.agv(i).goal != last_goal_[i]) goal_since_[i] = fleet.period();
    last_goal_[i] = fleet.agv(i).goal;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return goal_since_[a] != goal_since_[b] ? goal_since_[a] > goal_since_[b] : tie_[a] < tie_[b];
  });
  std::vector<double> rank(n);
  for (int pos = 0; pos < n; ++pos) rank[order[pos]] = static_cast<double>(pos) / n;
  return rank;
}

std::vector<AgvPlanState> PeriodController::plan_states(const FleetSnapshot& fleet) {
  const int n = fleet.size();
  TrafficDecisions decisions(n);
  decisions.rank = priority_ranks(fleet);
  for (const auto& policy : policies_) policy->apply(fleet, decisions);
  std::vector<AgvPlanState> states(n);
  for (int i = 0; i < n; ++i) {
    const AgvStatus& agv = fleet.agv(i);
    AgvPlanState& s = states[i];
    s.node = agv.node;
    s.goal = agv.goal;
    s.next_goal = agv.next_goal;
    s.after_dropoff = agv.after_dropoff;
    s.after_goal = fleet.after_goal(i);
    s.stall_periods = agv.stall_periods;
    s.rank = decisions.rank[i];
    const int next = fleet.preferred_next(i);
    const int ahead = next >= 0 ? fleet.standing(next) : -1;
    s.blocked = ahead >= 0;
    if (ahead >= 0 && fleet.agv(ahead).goal < 0) states[ahead].in_the_way = true;
    s.restrictions = std::move(decisions.restrictions[i]);
  }
  if (parking_.any()) parking_.assign(fleet, states);
  if (suggestion_) {
    std::vector<std::vector<int>> paths = suggestion_->paths(fleet, setup_.candidates.horizon);
    for (int i = 0; i < n; ++i) states[i].suggested = std::move(paths[i]);
  }
  return states;
}

void PeriodController::dump(const RoutingProblem& problem, int period, int replan) const {
  // A period's later plans (rolling re-planning) get the plan's number after the period's.
  const std::string name = replan == 0 ? fmt::format("{:06d}", period) : fmt::format("{:06d}-{}", period, replan);
  const auto stem = setup_.dump_problems / name;
  write_text_file_atomically(stem.string() + ".json", problem.to_json().dump() + "\n");
  write_text_file_atomically(stem.string() + ".lp", to_lp(problem));
}

PlannedMoves PeriodController::plan(const FleetSnapshot& fleet) {
  replan_ = fleet.period() == plan_period_ ? replan_ + 1 : 0;
  plan_period_ = fleet.period();
  const RoutingProblem problem = build_problem(*plant_, *distances_, plan_states(fleet), setup_.candidates);
  if (!setup_.dump_problems.empty()) dump(problem, fleet.period(), replan_);
  PlannedMoves moves;
  moves.problem_size = problem.num_vars();
  const auto solving = std::chrono::steady_clock::now();
  std::uint64_t seed = derive_seed(setup_.seed, seed_stream::period_solve_base + fleet.period());
  if (replan_ > 0) seed = derive_seed(seed, static_cast<std::uint64_t>(replan_));
  SolveOutcome outcome = solver_->solve(problem, seed);
  moves.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - solving).count();
  moves.hit_limit = outcome.hit_limit;
  moves.gap = outcome.gap;
  Assignment plan = std::move(outcome.assignment);
  if (!is_feasible(problem, plan)) {
    moves.fallback = true;
    if (setup_.component_fallback)
      moves.fallback_components = replace_broken_components(problem, plan, greedy_plan(problem));
    else
      plan = greedy_plan(problem);
  }
  const int horizon = setup_.candidates.horizon;
  for (int i = 0; i < fleet.size(); ++i) {
    const auto& nodes = problem.routes[i][plan[i]].nodes;
    std::vector<int>& steps = moves.nodes.emplace_back();
    for (int t = 1; t <= horizon; ++t)
      steps.push_back(plant_->index_of(nodes[std::min<std::size_t>(t, nodes.size() - 1)]));
  }
  if (rescue_) {
    const auto rescuing = std::chrono::steady_clock::now();
    if (rescue_->apply(fleet, moves))
      moves.solve_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - rescuing).count();
  }
  // Rolling re-planning: only the first steps are executed; the world asks again after them.
  if (setup_.replan_every > 0 && setup_.replan_every < horizon)
    for (std::vector<int>& steps : moves.nodes) steps.resize(setup_.replan_every);
  return moves;
}

}  // namespace agvroute
