// `agvroute bench quality`: the share of non-trivial default-plant periods where each solver's
// plan is the exact optimum, and the time per period (experiments/benchmarks.hpp).
#include <memory>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/benchmarks.hpp"

namespace agvroute::cli {

namespace {

void add_bench_quality_command(CLI::App& app) {
  auto flags = std::make_shared<experiments::QualityBenchConfig>();
  SimulationConfig& sim = flags->simulation;
  flags->solver_options.reads = 20;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "quality", "share of non-trivial default-plant periods where each solver's plan is the exact optimum, "
                 "and the time per period");
  add_recorded_run_options(*cmd, sim.agvs, sim.iterations, sim.seed, flags->solve_seed,
                           "seed of the solvers (period p uses derive_seed(seed, p))");
  cmd->add_option("--solvers", flags->solvers, "solvers to run")->delimiter(',')->capture_default_str();
  add_solver_options(*cmd, flags->solver_options);
  cmd->callback([flags] { experiments::run_quality_bench(*flags, stdout); });
}

}  // namespace

AGVROUTE_COMMAND(85, add_bench_quality_command);

}  // namespace agvroute::cli
