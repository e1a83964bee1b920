#include <memory>

#include <fmt/format.h>

#include "experiments/benchmarks.hpp"
#include "util/progress.hpp"

namespace agvroute::experiments {

void run_deadlock_bench(const DeadlockBenchConfig& config, std::FILE* out) {
  std::vector<std::string> controllers = config.controllers;
  if (controllers.empty()) controllers = {"exact", "greedy", "sa-onehot", "pibt"};
  const SimulationConfig& sim = config.simulation;
  fmt::print(out, "{} AGVs, {} periods of {} steps, seed {}, annealers {} reads per period\n\n", sim.agvs,
             sim.iterations, sim.candidates.horizon, sim.seed, config.solver_options.reads);
  fmt::print(out, "| plant | solver | objective | completed tasks | working rate | max stall | deadlocks (det./res.) | "
                  "collisions | fallbacks | solve p50 ms |\n");
  fmt::print(out, "|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [plant_name, plant] : config.plants)
    for (const auto& name : controllers)
      for (const Objective objective : {Objective::deadlock_aware, Objective::paper}) {
        auto controller = make_controller(name, config.solver_options);
        if (!controller->pursues_objective() && objective == Objective::paper) continue;  // one row is enough
        SimulationConfig run = sim;
        run.candidates.objective = objective;
        SimulationResult result;
        {
          ProgressBar bar(plant_name + " " + name, run.iterations);
          result = simulate(plant, *controller, run, [&](int done, int, int completed) {
            bar.update(done, fmt::format("periods, {} tasks", completed));
          });
        }
        const nlohmann::json summary = summary_json(result);
        fmt::print(out, "| {} | {} | {} | {} | {:.1f} % | {} | {}/{} | {} | {} | {:.2f} |\n", plant_name, name,
                   result.objective, result.completed_tasks, 100 * result.working_rate, result.max_stall_periods,
                   result.deadlocks_detected, result.deadlocks_resolved, result.collisions, result.fallbacks,
                   summary["solve_ms"]["p50"].get<double>());
        std::fflush(out);
      }
}

}  // namespace agvroute::experiments
