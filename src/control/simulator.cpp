#include "control/simulator.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "control/checker.hpp"
#include "control/deadlock.hpp"
#include "control/period_controller.hpp"
#include "control/policies/congestion_pricing.hpp"
#include "control/world.hpp"
#include "control/seed_streams.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"
#include "util/statistics.hpp"

namespace agvroute {

std::vector<int> choose_start_nodes(const Plant& plant, const SimulationConfig& config) {
  if (config.agvs < 1) fail_input("--agvs", "must be at least 1");
  if (config.agvs > plant.num_nodes())
    fail_input("--agvs", fmt::format("{} AGVs do not fit on a plant of {} nodes", config.agvs, plant.num_nodes()));
  std::vector<int> starts;
  if (!config.start_nodes.empty()) {
    if (static_cast<int>(config.start_nodes.size()) != config.agvs)
      fail_input("--starts", fmt::format("{} start nodes given for {} AGVs", config.start_nodes.size(), config.agvs));
    for (int id : config.start_nodes) {
      const int index = plant.index_of(id);
      if (index < 0) fail_input("--starts", fmt::format("unknown node id {}", id));
      if (std::find(starts.begin(), starts.end(), index) != starts.end())
        fail_input("--starts", fmt::format("node {} is given twice", plant.id_text(index)));
      starts.push_back(index);
    }
    return starts;
  }
  std::vector<int> all(plant.num_nodes());
  std::iota(all.begin(), all.end(), 0);
  Rng rng(derive_seed(config.seed, seed_stream::start_nodes));
  for (int k = 0; k < config.agvs; ++k) std::swap(all[k], all[k + rng.below(all.size() - k)]);
  return {all.begin(), all.begin() + config.agvs};
}

namespace {

void check_config(const SimulationConfig& config) {
  if (config.candidates.horizon < 1) fail_input("--horizon", "must be at least 1");
  if (config.candidates.candidates < 1) fail_input("--candidates", "must be at least 1");
  if (config.iterations < 0) fail_input("--iterations", "must be at least 0");
  if (config.settle_periods < 0) fail_input("--settle-periods", "must be at least 0");
  if (config.replan_every < -1 || config.replan_every > config.candidates.horizon)
    fail_input("--replan-every", fmt::format("{} steps: must be 0 (once per period) up to the horizon ({})",
                                             config.replan_every, config.candidates.horizon));
}

ControllerSetup controller_setup(const SimulationConfig& config) {
  return {config.agvs,          config.seed,         config.candidates,        config.traffic,
          config.dump_problems, config.replan_every, config.component_fallback};
}

}  // namespace

bool effective_task_swaps(const SimulationConfig& config) {
  if (config.candidates.objective != Objective::deadlock_aware) return false;
  return config.task_swaps.value_or(config.agvs <= kFleetDispatchUpTo);
}

TaskDispatch effective_dispatch(const SimulationConfig& config) {
  if (config.dispatch != TaskDispatch::automatic) return config.dispatch;
  return config.candidates.objective == Objective::deadlock_aware && config.agvs <= kFleetDispatchUpTo
             ? TaskDispatch::assignment
             : TaskDispatch::first_come;
}

SimulationResult simulate(const Plant& plant, Controller& controller, const SimulationConfig& given,
                          const ProgressCallback& progress) {
  check_config(given);
  check_faults(given.faults, plant, given.agvs);
  // Random blocked windows become part of the run's configuration, so the summary lists them.
  SimulationConfig config = given;
  config.candidates.max_waits = effective_max_waits(config.candidates, controller);
  config.candidates.route_search = effective_route_search(config.candidates.route_search, config.agvs, plant.num_nodes());
  config.replan_every = effective_replan_every(config.replan_every, config.candidates, config.agvs, controller);
  config.task_swaps = effective_task_swaps(config);
  config.dispatch = effective_dispatch(config);
  for (const BlockedWindow& w : person_windows(given.faults, plant, given.iterations * given.candidates.horizon,
                                               derive_seed(given.seed, seed_stream::people), 1.0 / given.speed_mps))
    config.faults.blocked.push_back(w);
  DistanceTable distances(plant);  // rows of goals no AGV holds are freed between periods
  SimulationResult result;
  result.config = config;
  result.node_ids = plant.id_table();
  // Reserving a loaded AGV's next task serves the deadlock-aware problem's routes past the
  // drop-off; the paper's problem and PIBT get their tasks on arrival, as before.
  const bool reserve = config.candidates.onward_past_dropoff &&
                       config.candidates.objective == Objective::deadlock_aware && controller.pursues_objective();
  World world(plant, distances, config, result, reserve);
  controller.start(plant, distances, controller_setup(config));
  result.solver = controller.name();
  result.objective = controller.objective();
  const int horizon = config.candidates.horizon;
  for (int period = 0; period < config.iterations + config.settle_periods; ++period) {
    if (period >= config.iterations) {
      if (period == config.iterations) world.end_measurement();
      if (!world.measured_deadlock_open()) break;
    }
    world.begin_period();
    const std::vector<int> goals = world.goals();
    double solve_ms = 0;
    int problem_size = 0;
    for (int t = 0; t < horizon;) {
      const FleetSnapshot fleet = world.snapshot_for_planning(period, period * horizon + t);
      const PlannedMoves moves = controller.plan(fleet);
      solve_ms += moves.solve_ms;
      problem_size += moves.problem_size;
      result.fallbacks += moves.fallback;
      result.fallback_components += moves.fallback_components;
      result.limit_hits += moves.hit_limit;
      result.worst_gap = std::max(result.worst_gap, moves.gap);
      world.follow(fleet, moves);
      for (int s = 0; s < moves.steps() && t < horizon; ++s, ++t) world.step(period * horizon + t + 1);
    }
    result.solve_ms.push_back(solve_ms);
    result.problem_sizes.push_back(problem_size);
    world.end_period(period, goals);
    // Rows of goals nobody holds are freed once they outnumber the held ones: rows asked every
    // period (the task pool's pick-ups, say) are not made again each period, and a long run
    // holds at most about twice the rows its fleet's tasks need, not one per station ever asked.
    std::vector<int> held = world.held_goals();
    std::sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
    if (distances.rows_filled() > 2 * static_cast<int>(held.size()) + 64) distances.keep_rows(held);
    if (progress && period < config.iterations) progress(period + 1, config.iterations, result.completed_tasks);
  }
  world.finish();
  if (config.faults.any()) {
    result.faults_summary = faults_json(config.faults, result.faults, plant);
    result.faults_trace = fault_trace_json(config.faults, result.faults, plant);
  }
  return result;
}

namespace {

// The greedy solver, keeping every problem it is given.
class RecordingGreedy final : public Solver {
 public:
  explicit RecordingGreedy(std::vector<RoutingProblem>& problems) : problems_(problems) {}
  std::string name() const override { return "greedy"; }
  SolveOutcome solve(const RoutingProblem& problem, std::uint64_t) override {
    problems_.push_back(problem);
    SolveOutcome outcome;
    outcome.assignment = greedy_plan(problem);
    return outcome;
  }

 private:
  std::vector<RoutingProblem>& problems_;
};

}  // namespace

std::vector<RoutingProblem> record_greedy_problems(const Plant& plant, const SimulationConfig& config) {
  std::vector<RoutingProblem> problems;
  PeriodController recorder(std::make_unique<RecordingGreedy>(problems));
  // One problem a period unless asked otherwise: the benchmarks that solve these again count
  // periods (bench exact, quality, penalties).
  SimulationConfig once = config;
  if (once.replan_every < 0) once.replan_every = 0;
  simulate(plant, recorder, once);
  return problems;
}

nlohmann::json summary_json(const SimulationResult& r) {
  double mean = 0;
  for (double ms : r.solve_ms) mean += ms;
  if (!r.solve_ms.empty()) mean /= r.solve_ms.size();
  double mean_size = 0;
  int max_size = 0;
  for (int s : r.problem_sizes) {
    mean_size += s;
    max_size = std::max(max_size, s);
  }
  if (!r.problem_sizes.empty()) mean_size /= r.problem_sizes.size();
  const auto max_ms = r.solve_ms.empty() ? 0.0 : *std::max_element(r.solve_ms.begin(), r.solve_ms.end());
  nlohmann::json summary = {{"solver", r.solver},
          {"agvs", r.config.agvs},
          {"iterations", r.config.iterations},
          {"horizon", r.config.candidates.horizon},
          {"candidates", r.config.candidates.candidates},
          {"seed", r.config.seed},
          {"completed_tasks", r.completed_tasks},
          {"working_rate", r.working_rate},
          {"collisions", r.collisions},
          {"fallbacks", r.fallbacks},
          {"fallback_components", r.fallback_components},
          {"task_swaps_made", r.task_swaps},
          {"limit_hits", r.limit_hits},
          {"worst_gap", r.worst_gap},
          {"max_stall_periods", r.max_stall_periods},
          {"max_no_progress_periods", r.max_no_progress_periods},
          {"deadlocks_detected", r.deadlocks_detected},
          {"deadlocks_resolved", r.deadlocks_resolved},
          {"oldest_open_deadlock_periods", r.oldest_open_deadlock},
          {"objective", r.objective},
          {"problem_size", {{"mean", mean_size}, {"max", max_size}}},
          {"solve_ms",
           {{"mean", mean}, {"p50", percentile(r.solve_ms, 0.5)}, {"p99", percentile(r.solve_ms, 0.99)}, {"max", max_ms}}}};
  // The settings that shape the run beyond the solver, so that summary.json says how to rerun it.
  const CandidateOptions& c = r.config.candidates;
  const TrafficPolicyOptions& t = r.config.traffic;
  summary["settings"] = {
      {"objective", c.objective == Objective::paper ? "paper" : "deadlock-aware"},
      {"onward_past_pickup", c.onward_past_pickup},
      {"onward_past_dropoff", c.onward_past_dropoff},
      {"route_search", c.route_search == RouteSearch::windowed ? "windowed" : "full"},
      {"window_radius", window_radius(c)},
      {"max_waits", c.max_waits},
      {"evasion_routes", c.evasion_routes},
      {"priced_closures", c.priced_closures},
      {"aging", c.aging},
      {"priority_weight", c.priority},
      {"traffic_blocks", t.traffic_blocks},
      {"corridor_flow", t.corridor_flow},
      {"corridor_flow_contested", t.corridor_flow_contested},
      {"corridor_flow_memory", t.corridor_flow_memory},
      {"corridor_flow_contests", t.corridor_flow_contests},
      {"corridor_flow_only_ways", t.corridor_flow_only_ways},
      // 0 where the prices did not run (control/policies/congestion_pricing.hpp).
      {"congestion_price",
       congestion_prices_run(t.congestion_price, c.objective, c.route_search) ? t.congestion_price : 0.0},
      {"congestion_lookahead", t.congestion_lookahead > 0 ? t.congestion_lookahead : c.horizon},
      {"congestion_cap", t.congestion_cap},
      {"congestion_steerable_only", t.congestion_steerable_only},
      {"dead_end_stack", t.dead_end_stack},
      {"sidings", t.sidings},
      {"rescue_after", t.rescue_after},
      {"rescue_hold", t.rescue_hold},
      {"rescue_no_progress", t.rescue_no_progress},
      {"pibt_candidates", t.pibt_candidates},
      {"pibt_tie_cost", c.suggestion_tie_cost},
      {"fault_traps", t.fault_traps},
      {"parking", t.parking == ParkingMode::off ? "off" : t.parking == ParkingMode::marked ? "marked" : "auto"},
      {"deadlock_wait", r.config.deadlock_wait},
      {"dispatch", r.config.dispatch == TaskDispatch::assignment ? "assignment" : "first-come"},
      {"dispatch_lookahead", r.config.dispatch_lookahead},
      {"task_swaps", r.config.task_swaps.value_or(false)},
      {"replan_every", r.config.replan_every},
      {"component_fallback", r.config.component_fallback},
      {"speed_mps", r.config.speed_mps}};
  if (!r.faults_summary.is_null()) summary["faults"] = r.faults_summary;
  return summary;
}

nlohmann::json trace_json(const SimulationResult& r) {
  // Node numbers as ids: the same for integer-id plants, looked up for string-id ones.
  auto id = [&](int number) { return r.node_ids ? (*r.node_ids)[number] : nlohmann::json(number); };
  nlohmann::json positions = nlohmann::json::array();
  for (const auto& step : r.positions) {
    nlohmann::json row = nlohmann::json::array();
    for (int number : step) row.push_back(id(number));
    positions.push_back(std::move(row));
  }
  nlohmann::json tasks = nlohmann::json::array();
  for (const Task& t : r.tasks_used) tasks.push_back({{"id", t.id}, {"pickup", id(t.pickup)}, {"dropoff", id(t.dropoff)}});
  nlohmann::json events = nlohmann::json::array();
  for (const Event& e : r.events) events.push_back({{"t", e.t}, {"agv", e.agv}, {"type", e.type}, {"task", e.task}});
  nlohmann::json marks = nlohmann::json::array();
  for (const DeadlockMark& m : r.deadlock_periods)
    marks.push_back({{"period", m.period}, {"t", m.period * r.config.candidates.horizon}, {"agvs", m.agvs}});
  nlohmann::json trace = {{"format", "agvroute-trace/1"},
                           {"step_seconds", 1.0 / r.config.speed_mps},
                           {"horizon", r.config.candidates.horizon},
                           {"positions", positions},
                           {"tasks", tasks},
                           {"events", events},
                           {"deadlock_periods", marks}};
  if (!r.faults_trace.is_null()) trace["faults"] = r.faults_trace;
  return trace;
}

}  // namespace agvroute
