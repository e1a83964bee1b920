// `agvroute bench deadlock`: each controller with the deadlock-aware objective and with the
// paper's plain one (and pibt) on the two-way-aisle warehouse, the mixed plant and the default
// one-way plant (experiments/benchmarks.hpp).
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "experiments/benchmarks.hpp"

namespace agvroute::cli {

namespace {

struct BenchFlags {
  std::string plants_dir = "plants";
  experiments::DeadlockBenchConfig config;
};

void run_deadlock_bench(BenchFlags flags) {
  const std::filesystem::path dir = flags.plants_dir;
  flags.config.plants = {{"warehouse-two-way", Plant::load(dir / "warehouse-two-way.json")},
                         {"mixed", Plant::load(dir / "mixed.json")},
                         {"default", Plant::default_plant()}};
  experiments::run_deadlock_bench(flags.config, stdout);
}

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks that print a table");
  bench->require_subcommand(1);
  auto flags = std::make_shared<BenchFlags>();
  SimulationConfig& sim = flags->config.simulation;
  CLI::App* cmd = bench->add_subcommand(
      "deadlock", "deadlock-aware vs the paper's objective, and pibt, on the two-way warehouse and the default plant");
  cmd->add_option("--plants-dir", flags->plants_dir, "folder holding warehouse-two-way.json and mixed.json")->capture_default_str();
  cmd->add_option("--agvs", sim.agvs, "number of AGVs")->capture_default_str();
  cmd->add_option("--iterations", sim.iterations, "number of periods")->capture_default_str();
  cmd->add_option("--seed", sim.seed, "seed for start nodes and tasks")->capture_default_str();
  cmd->add_option("--solvers", flags->config.controllers, "solvers to run (default: exact, greedy, sa-onehot, pibt)")
      ->delimiter(',');
  // 20 reads reach the exact optimum in every default-plant period (docs/samplers.md); the
  // paper's 1000 would make this benchmark take an hour.
  flags->config.solver_options.reads = 20;
  add_solver_options(*cmd, flags->config.solver_options);
  cmd->callback([flags] { run_deadlock_bench(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(80, add_bench_command);

}  // namespace agvroute::cli
