#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "routing/qubo.hpp"
#include "samplers/report.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "util/errors.hpp"

namespace agvroute::cli {

namespace {

struct SolveFlags {
  std::string instance, solver = "exact", samples_file;
  std::uint64_t seed = 1;
  SolverOptions options;
};

void run_solve(const SolveFlags& flags) {
  auto solver = make_solver(flags.solver, flags.options);  // checks the solver's options
  if (!flags.samples_file.empty() && !is_annealer(flags.solver))
    fail_input("--samples", "solver \"" + flags.solver + "\" returns no samples (only the annealers do)");
  const RoutingProblem problem = RoutingProblem::load(flags.instance);
  const auto started = std::chrono::steady_clock::now();
  SolveOutcome outcome = solver->solve(problem, flags.seed);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  const bool valid = is_valid_assignment(problem, outcome.assignment);
  const bool feasible = valid && is_feasible(problem, outcome.assignment);
  nlohmann::json out = {{"solver", solver->name()}, {"feasible", feasible}, {"ms", ms},
                        {"assignment", outcome.assignment}, {"proven_optimal", outcome.proven_optimal}};
  out["objective"] = valid ? nlohmann::json(objective(problem, outcome.assignment)) : nlohmann::json();
  out["energy"] = valid ? nlohmann::json(build_qubo(problem, penalty_scheme(flags.options.penalties)).energy(to_variables(problem, outcome.assignment)))
                        : nlohmann::json();
  if (!outcome.note.empty()) out["note"] = outcome.note;
  if (outcome.samples) {
    // p_s and TTS are measured against the proven optimum (feasible energy == objective).
    const ExactResult exact = solve_exact_cbc(problem, flags.options.time_limit_s);
    const double e_min = objective(problem, exact.assignment);
    out["samples"] = sample_report(problem, *outcome.samples, e_min, outcome.initial_state.get());
    out["samples"]["e_min_proven"] = exact.proven_optimal;
    if (!flags.samples_file.empty()) save_sample_set(flags.samples_file, *outcome.samples);
  }
  fmt::print("{}\n", out.dump());
}

}  // namespace

namespace {

void add_solve_command(CLI::App& app) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* cmd = app.add_subcommand("solve", "solve one period's problem (an instance file) and print JSON");
  cmd->add_option("instance", flags->instance, "instance file (agvroute-problem/1 JSON)")->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--solver", flags->solver, "solver name")->capture_default_str();
  cmd->add_option("--seed", flags->seed, "seed for stochastic solvers (0 to 2^64 - 1)")->capture_default_str()
      ->check(seed_number());
  cmd->add_option("--samples", flags->samples_file,
                  "annealers: write every read as a SampleSet (JSON, Ocean's to_serializable() shape)")
      ->check(output_file());
  add_solver_options(*cmd, flags->options);
  cmd->callback([cmd, flags] {
    check_solver_flags(*cmd, flags->solver);
    run_solve(*flags);
  });
}

}  // namespace

AGVROUTE_COMMAND(20, add_solve_command);

}  // namespace agvroute::cli
