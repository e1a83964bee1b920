#include "control/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "control/checker.hpp"
#include "control/deadlock.hpp"
#include "control/traffic_blocks.hpp"
#include "control/pibt.hpp"
#include "control/yielding.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/json_number.hpp"
#include "util/rng.hpp"

namespace agvroute {

std::vector<Task> load_tasks(const std::filesystem::path& path, const Plant& plant) {
  const std::string source = path.string();
  nlohmann::json doc = read_json_file(path);
  const nlohmann::json* list = &doc;
  if (doc.is_object()) {
    if (!doc.contains("tasks")) fail_input(source, "missing \"tasks\"");
    list = &doc["tasks"];
  }
  if (!list->is_array()) fail_input(source, "\"tasks\" must be an array");
  std::vector<Task> tasks;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string where = fmt::format("{}: tasks[{}]", source, k);
    const auto& item = (*list)[k];
    if (!item.is_object() || !item.contains("pickup") || !item.contains("dropoff") ||
        !item["pickup"].is_number_integer() || !item["dropoff"].is_number_integer())
      fail_input(where, "needs whole-number \"pickup\" and \"dropoff\" node ids");
    constexpr int kMaxId = std::numeric_limits<int>::max();
    Task task{item.contains("id") ? json_int(item["id"], 0, kMaxId, where, "\"id\"") : static_cast<int>(k),
              json_int(item["pickup"], 0, kMaxId, where, "\"pickup\""),
              json_int(item["dropoff"], 0, kMaxId, where, "\"dropoff\"")};
    for (int id : {task.pickup, task.dropoff}) {
      const int index = plant.index_of(id);
      if (index < 0) fail_input(where, fmt::format("unknown node id {}", id));
      if (!plant.node(index).station) fail_input(where, fmt::format("node {} is not a station", id));
    }
    if (task.pickup == task.dropoff) fail_input(where, "pick-up and drop-off are the same station");
    tasks.push_back(task);
  }
  return tasks;
}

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
        fail_input("--starts", fmt::format("node {} is given twice", id));
      starts.push_back(index);
    }
    return starts;
  }
  std::vector<int> all(plant.num_nodes());
  std::iota(all.begin(), all.end(), 0);
  Rng rng(derive_seed(config.seed, 0x57a27));
  for (int k = 0; k < config.agvs; ++k) std::swap(all[k], all[k + rng.below(all.size() - k)]);
  return {all.begin(), all.begin() + config.agvs};
}

namespace {

// The shared task list: the given one, or an endless one drawn task by task from the seed.
class TaskSource {
 public:
  TaskSource(const Plant& plant, const SimulationConfig& config) : plant_(plant), seed_(config.seed) {
    if (config.tasks) {
      tasks_ = *config.tasks;
      finite_ = true;
    }
  }
  std::optional<Task> next() {
    if (finite_) {
      if (next_ >= tasks_.size()) return std::nullopt;
      return tasks_[next_++];
    }
    Rng rng(derive_seed(seed_, 0x7a5c0000 + next_));
    const auto& stations = plant_.stations();
    const int p = static_cast<int>(rng.below(stations.size()));
    int d = static_cast<int>(rng.below(stations.size() - 1));
    if (d >= p) ++d;
    Task task{static_cast<int>(next_++), plant_.node(stations[p]).id, plant_.node(stations[d]).id};
    return task;
  }

 private:
  const Plant& plant_;
  std::uint64_t seed_;
  std::vector<Task> tasks_;
  bool finite_ = false;
  std::size_t next_ = 0;
};

struct AgvState {
  int node = 0;  // index
  std::optional<Task> task;
  bool loaded = false;
  int stall_periods = 0;
};

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = p * (values.size() - 1);
  const auto low = static_cast<std::size_t>(rank);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (values[high] - values[low]) * (rank - low);
}

}  // namespace

SimulationResult simulate(const Plant& plant, Solver& solver, const SimulationConfig& config,
                          const ProgressCallback& progress) {
  if (config.candidates.horizon < 1) fail_input("--horizon", "must be at least 1");
  if (config.candidates.candidates < 1) fail_input("--candidates", "must be at least 1");
  if (config.iterations < 0) fail_input("--iterations", "must be at least 0");
  const DistanceTable distances(plant);
  SimulationResult result;
  result.solver = solver.name();
  result.config = config;
  TaskSource source(plant, config);
  const int horizon = config.candidates.horizon;
  const bool step_planner = dynamic_cast<PibtSolver*>(&solver) != nullptr;

  std::vector<AgvState> fleet;
  for (int start : choose_start_nodes(plant, config)) fleet.push_back({start, std::nullopt, false, 0});
  const int n = static_cast<int>(fleet.size());
  auto ids_now = [&] {
    std::vector<int> ids;
    for (const AgvState& agv : fleet) ids.push_back(plant.node(agv.node).id);
    return ids;
  };
  auto goal_of = [&](const AgvState& agv) {
    if (!agv.task) return -1;
    return plant.index_of(agv.loaded ? agv.task->dropoff : agv.task->pickup);
  };
  // Arrival logic, applied after every step (and at t = 0): load at the pick-up, complete at
  // the drop-off, then take the next task at once.
  auto arrive = [&](int t) {
    for (int i = 0; i < n; ++i) {
      AgvState& agv = fleet[i];
      while (true) {
        if (!agv.task) {
          agv.task = source.next();
          agv.loaded = false;
          if (!agv.task) break;
          result.tasks_used.push_back(*agv.task);
          result.events.push_back({t, i, "assigned", agv.task->id});
        }
        const int id = plant.node(agv.node).id;
        if (!agv.loaded && id == agv.task->pickup) {
          agv.loaded = true;
          result.events.push_back({t, i, "picked_up", agv.task->id});
        }
        if (agv.loaded && id == agv.task->dropoff) {
          result.events.push_back({t, i, "completed", agv.task->id});
          ++result.completed_tasks;
          agv.task.reset();
          continue;
        }
        break;
      }
    }
  };

  // The priority order of the deadlock-aware objective, as in PIBT: the AGV that has been
  // after its current goal longest goes first; fixed tie-breakers drawn from the seed.
  std::vector<int> goal_since(n, 0), last_goal(n, -2);
  std::vector<std::uint64_t> tie(n);
  {
    Rng rng(derive_seed(config.seed, 0x9a10));
    for (auto& value : tie) value = rng();
  }
  std::optional<Pibt> pibt;
  if (step_planner) pibt.emplace(plant, distances, n, derive_seed(config.seed, 0x9b));
  DeadlockTracker deadlocks(n);
  YieldRule yield_rule(n);
  TrafficBlocks blocks(plant, config.candidates.dead_end_stack);
  const bool aware = config.candidates.objective == Objective::deadlock_aware;

  result.positions.push_back(ids_now());
  arrive(0);
  long moved_steps = 0;
  std::vector<bool> moved(n);
  std::vector<int> before(n), after(n);
  auto execute_step = [&](int t) {
    for (int i = 0; i < n; ++i) {
      fleet[i].node = after[i];
      if (after[i] != before[i]) {
        moved[i] = true;
        ++moved_steps;
      }
    }
    result.collisions += count_step_violations(plant, before, after);
    result.positions.push_back(ids_now());
    arrive(t);
  };
  for (int period = 0; period < config.iterations; ++period) {
    std::vector<int> goals(n);
    for (int i = 0; i < n; ++i) {
      goals[i] = goal_of(fleet[i]);
      if (goals[i] != last_goal[i]) goal_since[i] = period;
      last_goal[i] = goals[i];
    }
    std::fill(moved.begin(), moved.end(), false);
    double solve_ms = 0;
    if (pibt) {
      for (int t = 1; t <= horizon; ++t) {
        std::vector<int> now_goals(n);
        for (int i = 0; i < n; ++i) {
          before[i] = fleet[i].node;
          now_goals[i] = goal_of(fleet[i]);
        }
        const auto planning = std::chrono::steady_clock::now();
        after = pibt->step(before, now_goals);
        solve_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - planning).count();
        execute_step(period * horizon + t);
      }
      result.problem_sizes.push_back(0);
    } else {
      std::vector<int> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return goal_since[a] != goal_since[b] ? goal_since[a] > goal_since[b] : tie[a] < tie[b];
      });
      std::vector<int> standing(plant.num_nodes(), -1);
      for (int i = 0; i < n; ++i) standing[fleet[i].node] = i;
      std::vector<AgvPlanState> plan_state(n);
      std::vector<int> next_of(n);
      for (int i = 0; i < n; ++i) {
        const AgvState& agv = fleet[i];
        AgvPlanState& s = plan_state[i];
        s.node = agv.node;
        s.goal = goals[i];
        if (agv.task && !agv.loaded) {
          s.after_goal = distances.to_station(plant.index_of(agv.task->pickup), plant.index_of(agv.task->dropoff));
          s.next_goal = plant.index_of(agv.task->dropoff);
        }
        s.stall_periods = agv.stall_periods;
        next_of[i] = preferred_next(plant, distances, agv.node, goals[i]);
        s.blocked = next_of[i] >= 0 && standing[next_of[i]] >= 0;
      }
      for (int pos = 0; pos < n; ++pos) plan_state[order[pos]].rank = static_cast<double>(pos) / n;
      for (int i = 0; i < n; ++i) {
        const int next = next_of[i];
        if (next >= 0 && standing[next] >= 0 && goals[standing[next]] < 0) plan_state[standing[next]].in_the_way = true;
      }
      if (aware && config.candidates.traffic_blocks) blocks.apply(plant, distances, plan_state, horizon);
      if (aware && config.candidates.sidings)
        yield_rule.apply(plant, distances, plan_state, period, horizon,
                         config.candidates.traffic_blocks ? &blocks : nullptr);
      const RoutingProblem problem = build_problem(plant, distances, plan_state, config.candidates);
      result.problem_sizes.push_back(problem.num_vars());
      if (!config.dump_problems.empty()) {
        const auto stem = config.dump_problems / fmt::format("{:06d}", period);
        write_text_file_atomically(stem.string() + ".json", problem.to_json().dump() + "\n");
        write_text_file_atomically(stem.string() + ".lp", to_lp(problem));
      }
      const auto solving = std::chrono::steady_clock::now();
      SolveOutcome outcome = solver.solve(problem, derive_seed(config.seed, 1000 + period));
      solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - solving).count();
      if (outcome.hit_limit) ++result.limit_hits;
      Assignment plan = std::move(outcome.assignment);
      if (!is_feasible(problem, plan)) {
        plan = greedy_plan(problem);
        ++result.fallbacks;
      }
      for (int t = 1; t <= horizon; ++t) {
        for (int i = 0; i < n; ++i) {
          const auto& nodes = problem.routes[i][plan[i]].nodes;
          before[i] = fleet[i].node;
          after[i] = plant.index_of(nodes[std::min<std::size_t>(t, nodes.size() - 1)]);
        }
        execute_step(period * horizon + t);
      }
    }
    result.solve_ms.push_back(solve_ms);

    std::vector<int> stalls(n);
    for (int i = 0; i < n; ++i) {
      const bool had_task = goals[i] >= 0;
      fleet[i].stall_periods = had_task && !moved[i] ? fleet[i].stall_periods + 1 : 0;
      result.max_stall_periods = std::max(result.max_stall_periods, fleet[i].stall_periods);
      stalls[i] = fleet[i].stall_periods;
    }
    std::vector<int> at(n), goals_now(n);
    for (int i = 0; i < n; ++i) {
      at[i] = fleet[i].node;
      goals_now[i] = goal_of(fleet[i]);
    }
    const std::vector<int> waits_for = wait_for_graph(plant, distances, at, goals_now, moved);
    std::vector<int> involved =
        deadlocks.update(waits_for, deadlocked_agvs(waits_for, goals_now, stalls, config.deadlock_wait));
    if (!involved.empty()) result.deadlock_periods.push_back({period, std::move(involved)});
    if (progress) progress(period + 1, config.iterations, result.completed_tasks);
  }
  result.deadlocks_detected = deadlocks.detected();
  result.deadlocks_resolved = deadlocks.resolved();
  const double agv_steps = static_cast<double>(n) * config.iterations * horizon;
  result.working_rate = agv_steps == 0 ? 0 : moved_steps / agv_steps;
  return result;
}

namespace {

class RecordingGreedy final : public Solver {
 public:
  std::string name() const override { return "greedy"; }
  SolveOutcome solve(const RoutingProblem& problem, std::uint64_t) override {
    problems.push_back(problem);
    SolveOutcome outcome;
    outcome.assignment = greedy_plan(problem);
    return outcome;
  }
  std::vector<RoutingProblem> problems;
};

}  // namespace

std::vector<RoutingProblem> record_greedy_problems(const Plant& plant, const SimulationConfig& config) {
  RecordingGreedy recorder;
  simulate(plant, recorder, config);
  return std::move(recorder.problems);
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
  return {{"solver", r.solver},
          {"agvs", r.config.agvs},
          {"iterations", r.config.iterations},
          {"horizon", r.config.candidates.horizon},
          {"candidates", r.config.candidates.candidates},
          {"seed", r.config.seed},
          {"completed_tasks", r.completed_tasks},
          {"working_rate", r.working_rate},
          {"collisions", r.collisions},
          {"fallbacks", r.fallbacks},
          {"limit_hits", r.limit_hits},
          {"max_stall_periods", r.max_stall_periods},
          {"deadlocks_detected", r.deadlocks_detected},
          {"deadlocks_resolved", r.deadlocks_resolved},
          {"objective", r.solver == "pibt" ? "pibt"
                        : r.config.candidates.objective == Objective::paper ? "paper" : "deadlock-aware"},
          {"problem_size", {{"mean", mean_size}, {"max", max_size}}},
          {"solve_ms",
           {{"mean", mean}, {"p50", percentile(r.solve_ms, 0.5)}, {"p99", percentile(r.solve_ms, 0.99)}, {"max", max_ms}}}};
}

nlohmann::json trace_json(const SimulationResult& r) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const Task& t : r.tasks_used) tasks.push_back({{"id", t.id}, {"pickup", t.pickup}, {"dropoff", t.dropoff}});
  nlohmann::json events = nlohmann::json::array();
  for (const Event& e : r.events) events.push_back({{"t", e.t}, {"agv", e.agv}, {"type", e.type}, {"task", e.task}});
  nlohmann::json marks = nlohmann::json::array();
  for (const DeadlockMark& m : r.deadlock_periods)
    marks.push_back({{"period", m.period}, {"t", m.period * r.config.candidates.horizon}, {"agvs", m.agvs}});
  return {{"format", "agvroute-trace/1"},
          {"step_seconds", 1.0 / r.config.speed_mps},
          {"horizon", r.config.candidates.horizon},
          {"positions", r.positions},
          {"tasks", tasks},
          {"events", events},
          {"deadlock_periods", marks}};
}

}  // namespace agvroute
