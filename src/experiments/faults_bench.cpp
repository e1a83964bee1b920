#include <fmt/format.h>

#include "experiments/benchmarks.hpp"
#include "util/files.hpp"
#include "util/progress.hpp"

namespace agvroute::experiments {

namespace {

struct Arm {
  std::string label;  // "none", "delay 5 %", "1 AGV down"
  double delay_prob = 0, agvs_down = 0;
  int broken_step = 0, broken_agv = -1, broken_steps = 0;  // one scheduled breakdown, when broken_agv >= 0
};

// Breakdowns per AGV-hour that leave `down` of `agvs` AGVs down on average: each AGV is down
// for a share down/agvs of the time, in stretches of the mean duration.
double breakdown_rate_for(double down, int agvs, const FaultConfig& faults, double step_seconds) {
  const double mean_steps = 0.5 * (faults.breakdown_min_steps + faults.breakdown_max_steps);
  const double share = down / agvs;
  return share / ((1 - share) * mean_steps * step_seconds / 3600.0);
}

}  // namespace

void run_faults_bench(const FaultsBenchConfig& config, std::FILE* out) {
  std::vector<Arm> arms{{"none"}};
  for (double p : config.delay_probs) arms.push_back({fmt::format("delay {:g} %", 100 * p), p, 0});
  for (double k : config.agvs_down) arms.push_back({fmt::format("{:g} AGV{} down", k, k == 1 ? "" : "s"), 0, k});
  const SimulationConfig& sim = config.simulation;
  if (config.one_down_periods > 0)
    for (const auto& [t, agv] : config.one_down)
      if (agv < sim.agvs)
        arms.push_back({fmt::format("AGV {} down from step {} for {} periods", agv, t, config.one_down_periods), 0, 0, t,
                        agv, config.one_down_periods * sim.candidates.horizon});
  const double step_seconds = 1.0 / sim.speed_mps;
  fmt::print(out, "{} AGVs, {} periods of {} steps, seed {}, annealers {} reads, breakdowns last {}..{} steps\n\n",
             sim.agvs, sim.iterations, sim.candidates.horizon, sim.seed, config.solver_options.reads,
             sim.faults.breakdown_min_steps, sim.faults.breakdown_max_steps);
  fmt::print(out, "| plant | solver | faults | AGVs down (mean) | completed tasks | of fault-free | working rate | "
                  "interlock holds | max stall not fault-bound | collisions |\n");
  fmt::print(out, "|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  std::string csv = "plant,solver,faults,delay_prob,breakdown_rate,agvs_down,completed_tasks,share_of_fault_free,"
                    "working_rate,interlock_holds,max_stall_not_fault_bound,collisions\n";
  for (const auto& [plant_name, plant] : config.plants)
    for (const auto& name : config.controllers) {
      int fault_free = 0;
      for (const Arm& arm : arms) {
        SimulationConfig run = sim;
        run.faults.delay_prob = arm.delay_prob;
        run.faults.breakdown_rate = arm.agvs_down > 0 ? breakdown_rate_for(arm.agvs_down, run.agvs, run.faults, step_seconds) : 0;
        if (arm.broken_agv >= 0) run.faults.scheduled_breakdowns.push_back({arm.broken_step, arm.broken_agv, arm.broken_steps});
        auto controller = make_controller(name, config.solver_options);
        SimulationResult result;
        {
          ProgressBar bar(fmt::format("{} {} {}", plant_name, name, arm.label), run.iterations);
          result = simulate(plant, *controller, run, [&](int done, int, int completed) {
            bar.update(done, fmt::format("periods, {} tasks", completed));
          });
        }
        if (arm.label == "none") fault_free = result.completed_tasks;
        long down_steps = 0;
        const int steps = run.iterations * run.candidates.horizon;
        for (const auto& b : result.faults.breakdowns) down_steps += std::min(b.to, steps + 1) - b.from;
        const double mean_down = steps == 0 ? 0 : static_cast<double>(down_steps) / steps;
        const double share = fault_free == 0 ? 0 : static_cast<double>(result.completed_tasks) / fault_free;
        const int holds = static_cast<int>(result.faults.holds.size());
        const int stall = arm.label == "none" ? result.max_stall_periods : result.faults.max_stall_not_fault_bound;
        fmt::print(out, "| {} | {} | {} | {:.2f} | {} | {:.1f} % | {:.1f} % | {} | {} | {} |\n", plant_name, name,
                   arm.label, mean_down, result.completed_tasks, 100 * share, 100 * result.working_rate, holds, stall,
                   result.collisions);
        std::fflush(out);
        csv += fmt::format("{},{},{},{},{},{:.4f},{},{:.4f},{:.4f},{},{},{}\n", plant_name, name, arm.label,
                           run.faults.delay_prob, run.faults.breakdown_rate, mean_down, result.completed_tasks, share,
                           result.working_rate, holds, stall, result.collisions);
      }
    }
  if (!config.csv.empty()) write_text_file_atomically(config.csv, csv);
}

}  // namespace agvroute::experiments
