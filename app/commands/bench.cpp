// `agvroute bench deadlock`: the issue-6 benchmark. On the two-way-aisle warehouse, the mixed
// plant and the default one-way plant it runs each solver with the deadlock-aware objective and with the
// paper's plain one (and pibt), same plant, tasks and seed, and prints one table row each.
#include <filesystem>
#include <memory>
#include <string_view>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "control/pibt.hpp"
#include "control/simulator.hpp"
#include "util/progress.hpp"

namespace agvroute::embedded {
extern const std::string_view warehouse_two_way_plant_json;
extern const std::string_view mixed_plant_json;
}  // namespace agvroute::embedded

namespace agvroute::cli {

namespace {

struct BenchFlags {
  std::string plants_dir;  // empty: the built-in copies of plants/*.json
  SimulationConfig config;
  SolverOptions solver_options;
  std::vector<std::string> solvers;
};

void run_deadlock_bench(const BenchFlags& flags) {
  std::vector<std::string> solvers = flags.solvers;
  if (solvers.empty()) {
    solvers = {"exact", "greedy"};
    for (const auto& name : solver_names())
      if (name == "sa-onehot") solvers.push_back(name);
    solvers.push_back("pibt");
  }
  // The repository's plants/ files, compiled in (CMakeLists.txt), unless --plants-dir names a folder.
  auto bench_plant = [&](const std::string& file, std::string_view built_in) {
    if (!flags.plants_dir.empty()) return Plant::load(std::filesystem::path(flags.plants_dir) / file);
    return Plant::from_json(nlohmann::json::parse(built_in), "built-in " + file);
  };
  const std::vector<std::pair<std::string, Plant>> plants = {
      {"warehouse-two-way", bench_plant("warehouse-two-way.json", embedded::warehouse_two_way_plant_json)},
      {"mixed", bench_plant("mixed.json", embedded::mixed_plant_json)},
      {"default", Plant::default_plant()}};
  fmt::print("{} AGVs, {} periods of {} steps, seed {}, annealers {} reads per period\n\n", flags.config.agvs,
             flags.config.iterations, flags.config.candidates.horizon, flags.config.seed, flags.solver_options.reads);
  fmt::print("| plant | solver | objective | completed tasks | working rate | max stall | deadlocks (det./res.) | "
             "collisions | fallbacks | solve p50 ms |\n");
  fmt::print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [plant_name, plant] : plants)
    for (const auto& solver_name : solvers)
      for (const Objective objective : {Objective::deadlock_aware, Objective::paper}) {
        if (solver_name == "pibt" && objective == Objective::paper) continue;  // pibt has no objective
        SimulationConfig config = flags.config;
        config.candidates.objective = objective;
        auto solver = make_controller(solver_name, flags.solver_options);
        SimulationResult result;
        {
          ProgressBar bar(plant_name + " " + solver_name, config.iterations);
          result = simulate(plant, *solver, config, [&](int done, int, int completed) {
            bar.update(done, fmt::format("periods, {} tasks", completed));
          });
        }
        const nlohmann::json summary = summary_json(result);
        fmt::print("| {} | {} | {} | {} | {:.1f} % | {} | {}/{} | {} | {} | {:.2f} |\n", plant_name, solver_name,
                   summary["objective"].get<std::string>(), result.completed_tasks, 100 * result.working_rate,
                   result.max_stall_periods, result.deadlocks_detected, result.deadlocks_resolved, result.collisions,
                   result.fallbacks, summary["solve_ms"]["p50"].get<double>());
        std::fflush(stdout);
      }
}

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks that print a table");
  bench->require_subcommand(1);
  auto flags = std::make_shared<BenchFlags>();
  CLI::App* cmd = bench->add_subcommand(
      "deadlock", "deadlock-aware vs the paper's objective, and pibt, on the two-way warehouse and the default plant");
  cmd->add_option("--plants-dir", flags->plants_dir, "folder holding warehouse-two-way.json and mixed.json (default: the copies built in from plants/)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--agvs", flags->config.agvs, "number of AGVs")->capture_default_str();
  cmd->add_option("--iterations", flags->config.iterations, "number of periods")->capture_default_str();
  cmd->add_option("--seed", flags->config.seed, "seed for start nodes and tasks")->capture_default_str()
      ->check(seed_number());
  cmd->add_option("--solvers", flags->solvers, "solvers to run (default: exact, greedy, sa-onehot if registered, pibt)")
      ->delimiter(',');
  // 20 reads reach the exact optimum in every default-plant period (docs/samplers.md); the
  // paper's 1000 would make this benchmark take an hour.
  flags->solver_options.reads = 20;
  add_solver_options(*cmd, flags->solver_options);
  cmd->callback([flags] { run_deadlock_bench(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(80, add_bench_command);

}  // namespace agvroute::cli
