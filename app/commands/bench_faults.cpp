// `agvroute bench faults`: how each controller degrades under delays and breakdowns on the
// default plant and the two-way warehouse (experiments/benchmarks.hpp, docs/faults.md).
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "experiments/benchmarks.hpp"
#include "util/errors.hpp"

namespace agvroute::cli {

namespace {

struct FaultsBenchFlags {
  std::string plants_dir = "plants";
  experiments::FaultsBenchConfig config;
};

void add_bench_faults_command(CLI::App& app) {
  auto flags = std::make_shared<FaultsBenchFlags>();
  SimulationConfig& sim = flags->config.simulation;
  flags->config.solver_options.reads = 20;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "faults", "completed tasks, interlock holds and stalls under per-step delays and breakdowns, per solver");
  cmd->add_option("--plants-dir", flags->plants_dir, "folder holding warehouse-two-way.json")->capture_default_str();
  cmd->add_option("--agvs", sim.agvs, "number of AGVs")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("--iterations", sim.iterations, "number of periods")->capture_default_str()->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", sim.seed, "seed for start nodes, tasks and faults")->capture_default_str();
  cmd->add_option("--solvers", flags->config.controllers, "solvers to run")->delimiter(',')->capture_default_str();
  cmd->add_option("--delays", flags->config.delay_probs, "per-step delay probabilities")->delimiter(',')
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--agvs-down", flags->config.agvs_down, "mean numbers of AGVs down at once (breakdown rates)")
      ->delimiter(',')->capture_default_str()->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--one-down-periods", flags->config.one_down_periods,
                  "periods one AGV stays broken down in the one-breakdown runs (0: none)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--csv", flags->config.csv, "also write one CSV line per run here");
  add_solver_options(*cmd, flags->config.solver_options);
  cmd->callback([flags] {
    for (double k : flags->config.agvs_down)
      if (k >= flags->config.simulation.agvs) fail_input("--agvs-down", "must be below the number of AGVs");
    experiments::FaultsBenchConfig config = flags->config;
    const std::filesystem::path dir = flags->plants_dir;
    config.plants = {{"default", Plant::default_plant()},
                     {"warehouse-two-way", Plant::load(dir / "warehouse-two-way.json")}};
    experiments::run_faults_bench(config, stdout);
  });
}

}  // namespace

AGVROUTE_COMMAND(86, add_bench_faults_command);

}  // namespace agvroute::cli
