// `agvroute bench penalties`: the legacy and the tight QUBO penalties on the same conflict
// components: weights, auto-scale factor, thermal ground-state probability, sampler ground share
// (experiments/penalties_bench.hpp).
#include <memory>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/penalties_bench.hpp"
#include "util/errors.hpp"

namespace agvroute::cli {

namespace {

void add_bench_penalties_command(CLI::App& app) {
  auto flags = std::make_shared<experiments::PenaltiesBenchConfig>();
  SimulationConfig& sim = flags->simulation;
  flags->solver_options.reads = 20;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "penalties", "legacy against tight QUBO penalties on the conflict components of the bench quality run: "
                   "weights, auto-scale factor, thermal ground-state probability at s = 0.99, sampler ground share");
  add_recorded_run_options(*cmd, sim.agvs, sim.iterations, sim.seed, flags->solve_seed,
                           "seed of the sampler (component c uses derive_seed(seed, c))");
  cmd->add_option("--sampler", flags->sampler, "annealing sampler run on each component")->capture_default_str();
  cmd->add_option("--thermal-max-vars", flags->thermal_max_vars,
                  "enumerate the Boltzmann distribution of components of at most this many variables (0 to 24)")
      ->capture_default_str()->check(whole_number(0, 24));
  add_solver_options(*cmd, flags->solver_options);
  cmd->callback([cmd, flags] {
    if (cmd->count("--penalties") > 0)
      fail_input("--penalties", "bench penalties always runs both schemes, legacy and tight");
    check_solver_flags(*cmd, flags->sampler);
    experiments::run_penalties_bench(*flags, stdout);
  });
}

}  // namespace

AGVROUTE_COMMAND(87, add_bench_penalties_command);

}  // namespace agvroute::cli
