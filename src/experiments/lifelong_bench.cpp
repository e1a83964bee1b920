// `agvroute bench lifelong`: goals reached in a fixed number of steps, per solver and fleet size,
// against a reference planner's goals on the same map (experiments/benchmarks.hpp).
#include <algorithm>
#include <chrono>
#include <memory>
#include <numeric>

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

// The reference's goals for `agvs` AGVs over `seeds` seeds: the mean of its first `seeds`
// "by_seed" figures (all it has if fewer; `used` says how many), else its "goals" (used = 1).
// 0: no row for that fleet.
double reference_goals(const nlohmann::json& reference, int agvs, int seeds, int& used) {
  used = 0;
  if (!reference.is_object()) return 0;
  for (const auto& row : reference.value("rows", nlohmann::json::array())) {
    if (!row.is_object() || row.value("agvs", -1) != agvs) continue;
    const nlohmann::json by_seed = row.value("by_seed", nlohmann::json::array());
    if (seeds > 1 && by_seed.is_array() && !by_seed.empty()) {
      double sum = 0;
      for (const auto& g : by_seed) {
        if (used == seeds) break;
        sum += g.get<double>();
        ++used;
      }
      return sum / used;
    }
    used = 1;
    return row.value("goals", 0);
  }
  return 0;
}

// One solver and fleet over the seeds: sums (the table divides by the seeds) and the worst stall.
struct SeedTally {
  std::vector<int> goals;
  double tasks = 0, detour = 0, working = 0, ms_per_period = 0;
  int worst_stall = 0, deadlocks_detected = 0, deadlocks_resolved = 0, collisions = 0;
};

}  // namespace

void run_lifelong_bench(const LifelongBenchConfig& config, std::FILE* out) {
  for (const std::string& name : config.solvers) make_controller(name, config.solver_options);  // checks names
  const int horizon = config.simulation.candidates.horizon;
  const int periods = (config.steps + horizon - 1) / horizon;
  const int seeds = std::max(1, config.seeds);
  const std::string reference_name =
      config.reference.is_object() ? config.reference.value("name", std::string("reference")) : std::string();
  const std::string seed_text = seeds == 1 ? fmt::format("seed {}", config.simulation.seed)
                                           : fmt::format("seeds {}–{} (means over them)", config.simulation.seed,
                                                         config.simulation.seed + static_cast<std::uint64_t>(seeds - 1));
  fmt::print(out, "bench lifelong: {} ({} nodes, {} stations), {} steps ({} periods of {} steps), {}, annealers {} reads\n",
             config.plant_name, config.plant.num_nodes(), config.plant.stations().size(), config.steps, periods, horizon,
             seed_text, config.solver_options.reads);
  if (!reference_name.empty())
    fmt::print(out, "reference: {} ({})\n", reference_name, config.reference.value("source", std::string("no source given")));
  // A reference counted over other steps gives no ratio.
  const int reference_steps = config.reference.is_object() ? config.reference.value("steps", 0) : 0;
  const bool comparable = !reference_name.empty() && (reference_steps == 0 || reference_steps == config.steps);
  if (!reference_name.empty() && !comparable)
    fmt::print(out, "{} counts {} steps, this run {}: no ratio (--steps {} for one)\n", reference_name, reference_steps,
               config.steps, reference_steps);
  fmt::print(out, "\n| solver | AGVs | goals{} | vs {} | tasks | steps per goal / shortest | working rate | max stall | "
                  "deadlocks (det./res.) | collisions | wall ms per period |\n",
             seeds > 1 ? " (mean) | goals per seed, min–max" : "", reference_name.empty() ? "reference" : reference_name);
  fmt::print(out, "|---|---:|---:|{}---:|---:|---:|---:|---:|---:|---:|---:|\n", seeds > 1 ? "---:|" : "");
  const DistanceTable distances(config.plant);
  int reference_seeds_used = 0;
  for (const std::string& name : config.solvers)
    for (const int agvs : config.fleets) {
      SeedTally tally;
      for (int k = 0; k < seeds; ++k) {
        SimulationConfig sim = config.simulation;
        sim.agvs = agvs;
        sim.iterations = periods;
        sim.seed = config.simulation.seed + static_cast<std::uint64_t>(k);
        auto controller = make_controller(name, config.solver_options);
        SimulationResult result;
        const auto start = std::chrono::steady_clock::now();
        {
          const std::string label =
              seeds == 1 ? fmt::format("{} {} AGVs", name, agvs) : fmt::format("{} {} AGVs seed {}", name, agvs, sim.seed);
          ProgressBar bar(label, periods);
          result = simulate(config.plant, *controller, sim,
                            [&](int done, int, int completed) { bar.update(done, fmt::format("periods, {} tasks", completed)); });
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        const LifelongStats stats = lifelong_stats(config.plant, distances, result, config.steps);
        tally.goals.push_back(stats.goals);
        tally.tasks += stats.tasks;
        tally.detour += stats.detour;
        tally.working += result.working_rate;
        tally.ms_per_period += ms / periods;
        tally.worst_stall = std::max(tally.worst_stall, result.max_stall_periods);
        tally.deadlocks_detected += result.deadlocks_detected;
        tally.deadlocks_resolved += result.deadlocks_resolved;
        tally.collisions += result.collisions;
      }
      const double goals = std::accumulate(tally.goals.begin(), tally.goals.end(), 0.0) / seeds;
      const auto [fewest, most] = std::minmax_element(tally.goals.begin(), tally.goals.end());
      int used = 0;
      const double ref = comparable ? reference_goals(config.reference, agvs, seeds, used) : 0;
      if (ref > 0) reference_seeds_used = std::max(reference_seeds_used, used);
      const std::string versus = ref > 0 ? fmt::format("{:.3f}", goals / ref) : "-";
      const std::string stall = tally.worst_stall > config.stall_bound ? fmt::format("**{}**", tally.worst_stall)
                                                                       : fmt::format("{}", tally.worst_stall);
      const std::string goal_cells =
          seeds == 1 ? fmt::format("{}", tally.goals.front())
                     : fmt::format("{:.1f} | {}–{}", goals, *fewest, *most);
      const std::string tasks = seeds == 1 ? fmt::format("{:.0f}", tally.tasks) : fmt::format("{:.1f}", tally.tasks / seeds);
      fmt::print(out, "| {} | {} | {} | {} | {} | {:.2f} | {:.1f} % | {} | {}/{} | {} | {:.0f} |\n", name, agvs, goal_cells,
                 versus, tasks, tally.detour / seeds, 100 * tally.working / seeds, stall,
                 tally.deadlocks_detected, tally.deadlocks_resolved, tally.collisions, tally.ms_per_period / seeds);
      std::fflush(out);
    }
  fmt::print(out, "\ngoals: pick-ups and drop-offs reached within the steps (RHCR counts goals); max stall in periods, "
                  "over {} in bold{}.\n",
             config.stall_bound, seeds > 1 ? "; deadlocks and collisions summed over the seeds" : "");
  if (seeds > 1 && reference_seeds_used > 1)
    fmt::print(out, "vs {}: our mean over its mean over its first {} seeds (its seeds draw its own starts and goals; only "
                    "the means compare).\n",
               reference_name, reference_seeds_used);
}

}  // namespace agvroute::experiments
