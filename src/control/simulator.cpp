#include "control/simulator.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "control/checker.hpp"
#include "control/deadlock.hpp"
#include "control/period_controller.hpp"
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
}

struct AgvState {
  int node = 0;  // index
  std::optional<Task> task;
  bool loaded = false;
  int stall_periods = 0;
};

// The fleet as it is, and everything that happens to it, recorded into `result`.
class World {
 public:
  World(const Plant& plant, const DistanceTable& distances, const SimulationConfig& config, SimulationResult& result)
      : plant_(plant), distances_(distances), config_(config), result_(result),
        tasks_(plant, config.seed, config.tasks), deadlocks_(config.agvs) {
    for (int start : choose_start_nodes(plant, config)) fleet_.push_back({start, std::nullopt, false, 0});
    result_.positions.push_back(ids_now());
    arrive(0);
  }
  int size() const { return static_cast<int>(fleet_.size()); }

  FleetSnapshot snapshot(int period, int time) const {
    std::vector<AgvStatus> agvs;
    for (const AgvState& agv : fleet_) {
      AgvStatus& s = agvs.emplace_back();
      s.node = agv.node;
      s.goal = goal_of(agv);
      s.loaded = agv.loaded;
      s.stall_periods = agv.stall_periods;
      if (agv.task && !agv.loaded) s.next_goal = plant_.index_of(agv.task->dropoff);
    }
    return FleetSnapshot(plant_, distances_, period, time, std::move(agvs));
  }

  // Moves every AGV to its next node, checks the step, and hands out tasks.
  void step(const std::vector<int>& after, int t) {
    std::vector<int> before(size());
    for (int i = 0; i < size(); ++i) {
      before[i] = fleet_[i].node;
      fleet_[i].node = after[i];
      if (after[i] != before[i]) {
        moved_[i] = true;
        ++moved_steps_;
      }
    }
    result_.collisions += count_step_violations(plant_, before, after);
    result_.positions.push_back(ids_now());
    arrive(t);
  }

  void begin_period() { moved_.assign(size(), false); }
  // Stall counts and deadlocks at the end of a period; `goals` are the goals it began with.
  void end_period(int period, const std::vector<int>& goals) {
    std::vector<int> stalls(size());
    for (int i = 0; i < size(); ++i) {
      const bool had_task = goals[i] >= 0;
      fleet_[i].stall_periods = had_task && !moved_[i] ? fleet_[i].stall_periods + 1 : 0;
      result_.max_stall_periods = std::max(result_.max_stall_periods, fleet_[i].stall_periods);
      stalls[i] = fleet_[i].stall_periods;
    }
    const FleetSnapshot now = snapshot(period + 1, 0);
    std::vector<int> goals_now(size());
    for (int i = 0; i < size(); ++i) goals_now[i] = now.agv(i).goal;
    const std::vector<int> waits_for = wait_for_graph(now, moved_);
    std::vector<int> involved =
        deadlocks_.update(waits_for, deadlocked_agvs(waits_for, goals_now, stalls, config_.deadlock_wait));
    if (!involved.empty()) result_.deadlock_periods.push_back({period, std::move(involved)});
  }

  void finish() {
    result_.deadlocks_detected = deadlocks_.detected();
    result_.deadlocks_resolved = deadlocks_.resolved();
    const double agv_steps = static_cast<double>(size()) * config_.iterations * config_.candidates.horizon;
    result_.working_rate = agv_steps == 0 ? 0 : moved_steps_ / agv_steps;
  }

 private:
  int goal_of(const AgvState& agv) const {
    if (!agv.task) return -1;
    return plant_.index_of(agv.loaded ? agv.task->dropoff : agv.task->pickup);
  }
  std::vector<int> ids_now() const {
    std::vector<int> ids;
    for (const AgvState& agv : fleet_) ids.push_back(plant_.node(agv.node).id);
    return ids;
  }
  // After every step (and at t = 0): load at the pick-up, complete at the drop-off, then take
  // the next task at once.
  void arrive(int t) {
    for (int i = 0; i < size(); ++i) {
      AgvState& agv = fleet_[i];
      while (true) {
        if (!agv.task) {
          agv.task = tasks_.next();
          agv.loaded = false;
          if (!agv.task) break;
          result_.tasks_used.push_back(*agv.task);
          result_.events.push_back({t, i, "assigned", agv.task->id});
        }
        const int id = plant_.node(agv.node).id;
        if (!agv.loaded && id == agv.task->pickup) {
          agv.loaded = true;
          result_.events.push_back({t, i, "picked_up", agv.task->id});
        }
        if (agv.loaded && id == agv.task->dropoff) {
          result_.events.push_back({t, i, "completed", agv.task->id});
          ++result_.completed_tasks;
          agv.task.reset();
          continue;
        }
        break;
      }
    }
  }

  const Plant& plant_;
  const DistanceTable& distances_;
  const SimulationConfig& config_;
  SimulationResult& result_;
  TaskSource tasks_;
  DeadlockTracker deadlocks_;
  std::vector<AgvState> fleet_;
  std::vector<bool> moved_;
  long moved_steps_ = 0;
};

ControllerSetup controller_setup(const SimulationConfig& config) {
  return {config.agvs, config.seed, config.candidates, config.traffic, config.dump_problems};
}

}  // namespace

SimulationResult simulate(const Plant& plant, Controller& controller, const SimulationConfig& config,
                          const ProgressCallback& progress) {
  check_config(config);
  const DistanceTable distances(plant);
  SimulationResult result;
  result.config = config;
  result.node_ids = plant.id_table();
  World world(plant, distances, config, result);
  controller.start(plant, distances, controller_setup(config));
  result.solver = controller.name();
  result.objective = controller.objective();
  const int horizon = config.candidates.horizon;
  for (int period = 0; period < config.iterations; ++period) {
    world.begin_period();
    std::vector<int> goals;
    double solve_ms = 0;
    int problem_size = 0;
    for (int t = 0; t < horizon;) {
      const FleetSnapshot fleet = world.snapshot(period, period * horizon + t);
      if (t == 0)
        for (const AgvStatus& agv : fleet.agvs()) goals.push_back(agv.goal);
      const PlannedMoves moves = controller.plan(fleet);
      solve_ms += moves.solve_ms;
      problem_size += moves.problem_size;
      result.fallbacks += moves.fallback;
      result.limit_hits += moves.hit_limit;
      for (int s = 0; s < moves.steps() && t < horizon; ++s, ++t) {
        std::vector<int> after(world.size());
        for (int i = 0; i < world.size(); ++i) after[i] = moves.nodes[i][s];
        world.step(after, period * horizon + t + 1);
      }
    }
    result.solve_ms.push_back(solve_ms);
    result.problem_sizes.push_back(problem_size);
    world.end_period(period, goals);
    if (progress) progress(period + 1, config.iterations, result.completed_tasks);
  }
  world.finish();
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
  simulate(plant, recorder, config);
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
          {"objective", r.objective},
          {"problem_size", {{"mean", mean_size}, {"max", max_size}}},
          {"solve_ms",
           {{"mean", mean}, {"p50", percentile(r.solve_ms, 0.5)}, {"p99", percentile(r.solve_ms, 0.99)}, {"max", max_ms}}}};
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
  return {{"format", "agvroute-trace/1"},
          {"step_seconds", 1.0 / r.config.speed_mps},
          {"horizon", r.config.candidates.horizon},
          {"positions", positions},
          {"tasks", tasks},
          {"events", events},
          {"deadlock_periods", marks}};
}

}  // namespace agvroute
