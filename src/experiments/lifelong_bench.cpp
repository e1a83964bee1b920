// `agvroute bench lifelong`: goals reached in a fixed number of steps, per solver and fleet size,
// against a reference planner's goals on the same map (experiments/benchmarks.hpp).
#include <algorithm>
#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "experiments/benchmarks.hpp"
#include "util/progress.hpp"

namespace agvroute::experiments {

LifelongStats lifelong_stats(const Plant& plant, const DistanceTable& distances, const SimulationResult& run, int steps) {
  LifelongStats stats;
  std::vector<int> goal_of_task;  // task id -> its tasks_used entry
  for (std::size_t k = 0; k < run.tasks_used.size(); ++k) {
    const int id = run.tasks_used[k].id;
    if (id >= static_cast<int>(goal_of_task.size())) goal_of_task.resize(id + 1, -1);
    goal_of_task[id] = static_cast<int>(k);
  }
  const int agvs = run.positions.empty() ? 0 : static_cast<int>(run.positions.front().size());
  std::vector<int> leg_start(agvs, -1);  // step the AGV's current leg began (-1: none)
  std::vector<bool> next_waiting(agvs, false);  // a next task assigned before the current one's drop-off
  long long taken = 0, shortest = 0;
  for (const Event& e : run.events) {
    if (e.t > steps) break;
    if (e.type == "assigned") {
      if (leg_start[e.agv] < 0)
        leg_start[e.agv] = e.t;
      else
        next_waiting[e.agv] = true;
      continue;
    }
    if (e.type == "released") {
      leg_start[e.agv] = -1;
      next_waiting[e.agv] = false;
      continue;
    }
    const bool pickup = e.type == "picked_up";
    if (!pickup && e.type != "completed") continue;
    ++stats.goals;
    if (!pickup) ++stats.tasks;
    const int k = e.task < static_cast<int>(goal_of_task.size()) ? goal_of_task[e.task] : -1;
    if (k >= 0 && leg_start[e.agv] >= 0) {
      const Task& task = run.tasks_used[k];
      const int goal = plant.index_of(pickup ? task.pickup : task.dropoff);
      const int from = plant.index_of(run.positions[leg_start[e.agv]][e.agv]);
      const int d = distances.distance(from, goal);
      if (d < DistanceTable::kUnreachable) {
        taken += e.t - leg_start[e.agv];
        shortest += d;
      }
    }
    leg_start[e.agv] = pickup || next_waiting[e.agv] ? e.t : -1;
    if (!pickup) next_waiting[e.agv] = false;
  }
  stats.detour = shortest > 0 ? static_cast<double>(taken) / static_cast<double>(shortest) : 0;
  return stats;
}

namespace {

int reference_goals(const nlohmann::json& reference, int agvs) {
  if (!reference.is_object()) return 0;
  for (const auto& row : reference.value("rows", nlohmann::json::array()))
    if (row.is_object() && row.value("agvs", -1) == agvs) return row.value("goals", 0);
  return 0;
}

}  // namespace

void run_lifelong_bench(const LifelongBenchConfig& config, std::FILE* out) {
  for (const std::string& name : config.solvers) make_controller(name, config.solver_options);  // checks names
  const int horizon = config.simulation.candidates.horizon;
  const int periods = (config.steps + horizon - 1) / horizon;
  const std::string reference_name =
      config.reference.is_object() ? config.reference.value("name", std::string("reference")) : std::string();
  fmt::print(out, "bench lifelong: {} ({} nodes, {} stations), {} steps ({} periods of {} steps), seed {}, annealers {} reads\n",
             config.plant_name, config.plant.num_nodes(), config.plant.stations().size(), config.steps, periods, horizon,
             config.simulation.seed, config.solver_options.reads);
  if (!reference_name.empty())
    fmt::print(out, "reference: {} ({})\n", reference_name, config.reference.value("source", std::string("no source given")));
  fmt::print(out, "\n| solver | AGVs | goals | vs {} | tasks | steps per goal / shortest | working rate | max stall | "
                  "deadlocks (det./res.) | collisions | wall ms per period |\n",
             reference_name.empty() ? "reference" : reference_name);
  fmt::print(out, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const DistanceTable distances(config.plant);
  for (const std::string& name : config.solvers)
    for (const int agvs : config.fleets) {
      SimulationConfig sim = config.simulation;
      sim.agvs = agvs;
      sim.iterations = periods;
      auto controller = make_controller(name, config.solver_options);
      SimulationResult result;
      const auto start = std::chrono::steady_clock::now();
      {
        ProgressBar bar(fmt::format("{} {} AGVs", name, agvs), periods);
        result = simulate(config.plant, *controller, sim,
                          [&](int done, int, int completed) { bar.update(done, fmt::format("periods, {} tasks", completed)); });
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      const LifelongStats stats = lifelong_stats(config.plant, distances, result, config.steps);
      const int ref = reference_goals(config.reference, agvs);
      const std::string versus = ref > 0 ? fmt::format("{:.2f}", static_cast<double>(stats.goals) / ref) : "-";
      const std::string stall = result.max_stall_periods > config.stall_bound
                                    ? fmt::format("**{}**", result.max_stall_periods)
                                    : fmt::format("{}", result.max_stall_periods);
      fmt::print(out, "| {} | {} | {} | {} | {} | {:.2f} | {:.1f} % | {} | {}/{} | {} | {:.0f} |\n", name, agvs, stats.goals,
                 versus, stats.tasks, stats.detour, 100 * result.working_rate, stall, result.deadlocks_detected,
                 result.deadlocks_resolved, result.collisions, ms / periods);
      std::fflush(out);
    }
  fmt::print(out, "\ngoals: pick-ups and drop-offs reached within the steps (RHCR counts goals); max stall in periods, "
                  "over {} in bold.\n",
             config.stall_bound);
}

}  // namespace agvroute::experiments
