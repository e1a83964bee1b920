// `agvroute bench quality`: issue 3's quality target. It records every period's problem of a
// default-plant run under the greedy controller, keeps the non-trivial periods (some claim
// (resource, step) is shared by routes of two or more AGVs, i.e. the QUBO has a conflict
// penalty; greedy's plan there can be suboptimal), computes each one's exact optimum E_min
// with CBC and runs each solver on them as the controller would (Solver::solve, one seed per
// period). A period counts as solved when the plan the solver returns is feasible and its
// objective is E_min; the time is the wall time of the solve call.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "samplers/metrics.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"
#include "util/rng.hpp"

namespace agvroute::cli {

namespace {

struct QualityFlags {
  SimulationConfig config;
  std::uint64_t solve_seed = 1;
  SolverOptions solver_options;
  std::vector<std::string> solvers = {"sa-onehot", "sqa-reverse"};
};

struct Period {
  RoutingProblem problem;
  double e_min = 0;
};

bool has_conflict(const RoutingProblem& problem) {
  for (const auto& row : problem.claim_rows)
    for (std::size_t k = 1; k < row.size(); ++k)
      if (problem.agv_of[row[k]] != problem.agv_of[row[0]]) return true;
  return false;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// The flags that change what an annealer does, for the table's settings column.
std::string settings_text(const std::string& solver, const SolverOptions& o) {
  if (solver == "greedy" || solver == "greedy-literal") return "-";
  if (solver == "exact") return fmt::format("time limit {} s", o.time_limit_s);
  std::string text = fmt::format("{} reads", o.reads);
  if (solver.starts_with("sqa")) {
    text += fmt::format(", {} sweeps/us, P = {}, {} mK", o.sweeps_per_us > 0 ? fmt::format("{}", o.sweeps_per_us) : "default",
                        o.trotter_slices > 0 ? fmt::format("{}", o.trotter_slices) : "default", o.temperature_mk);
  } else {
    text += fmt::format(", {} sweeps", o.sweeps > 0 ? fmt::format("{}", o.sweeps) : "default");
  }
  if (solver.ends_with("-reverse")) text += fmt::format(", r = {}, pause {} us", o.reversal_distance, o.pause_us);
  if (!o.anneal_schedule.empty()) text += ", schedule " + o.anneal_schedule;
  if (o.threads > 1) text += fmt::format(", {} threads", o.threads);
  return text;
}

void run_quality_bench(const QualityFlags& flags) {
  std::vector<std::unique_ptr<Solver>> solvers;
  std::vector<std::string> settings;
  for (const auto& name : flags.solvers) {
    solvers.push_back(make_solver(name, flags.solver_options));
    std::string text = settings_text(name, flags.solver_options);
    if (is_annealer(name)) text += ", " + describe(submission_for(name, flags.solver_options));
    settings.push_back(std::move(text));
  }

  std::vector<Period> periods;
  {
    const std::vector<RoutingProblem> recorded = record_greedy_problems(Plant::default_plant(), flags.config);
    ProgressBar bar("exact optima", static_cast<int>(recorded.size()));
    for (std::size_t k = 0; k < recorded.size(); ++k) {
      if (has_conflict(recorded[k])) {
        const ExactResult exact = solve_exact_cbc(recorded[k], flags.solver_options.time_limit_s);
        if (!exact.proven_optimal)
          fmt::print(stderr, "agvroute: warning: period {}: CBC hit its time limit, E_min is an incumbent\n", k);
        periods.push_back({recorded[k], objective(recorded[k], exact.assignment)});
      }
      bar.update(static_cast<int>(k + 1));
    }
    bar.finish();
    fmt::print("default plant, {} AGVs, {} periods of {} steps, seed {}: {} non-trivial periods "
               "(a claim shared by two or more AGVs), solve seed {}\n\n",
               flags.config.agvs, flags.config.iterations, flags.config.candidates.horizon, flags.config.seed,
               periods.size(), flags.solve_seed);
  }

  fmt::print("| solver | settings | periods | optimum share | mean ms / period | p99 ms / period |\n");
  fmt::print("|---|---|---:|---:|---:|---:|\n");
  for (std::size_t s = 0; s < solvers.size(); ++s) {
    ProgressBar bar(flags.solvers[s], static_cast<int>(periods.size()));
    std::vector<double> ms;
    int hits = 0;
    for (std::size_t p = 0; p < periods.size(); ++p) {
      const auto started = std::chrono::steady_clock::now();
      const SolveOutcome outcome = solvers[s]->solve(periods[p].problem, derive_seed(flags.solve_seed, p));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
      const RoutingProblem& problem = periods[p].problem;
      if (is_valid_assignment(problem, outcome.assignment) && is_feasible(problem, outcome.assignment) &&
          is_at_energy(objective(problem, outcome.assignment), periods[p].e_min))
        ++hits;
      bar.update(static_cast<int>(p + 1), fmt::format("{} at optimum", hits));
    }
    bar.finish();
    double mean = 0;
    for (double t : ms) mean += t;
    if (!ms.empty()) mean /= static_cast<double>(ms.size());
    const double share = periods.empty() ? 0 : 100.0 * hits / static_cast<double>(periods.size());
    fmt::print("| {} | {} | {} | {:.1f} % | {:.1f} | {:.1f} |\n", flags.solvers[s],
               settings[s], periods.size(), share, mean,
               percentile(ms, 0.99));
    std::fflush(stdout);
  }
}

void add_bench_quality_command(CLI::App& app) {
  auto flags = std::make_shared<QualityFlags>();
  flags->config.agvs = 20;
  flags->config.iterations = 60;
  flags->config.seed = 1;
  flags->solver_options.reads = 20;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "quality", "share of non-trivial default-plant periods where each solver's plan is the exact optimum, "
                 "and the time per period");
  cmd->add_option("--agvs", flags->config.agvs, "number of AGVs")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--iterations", flags->config.iterations, "number of periods recorded")->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", flags->config.seed, "seed of the recorded run (start nodes, tasks)")->capture_default_str()
      ->check(seed_number());
  cmd->add_option("--solve-seed", flags->solve_seed, "seed of the solvers (period p uses derive_seed(seed, p))")
      ->capture_default_str()->check(seed_number());
  cmd->add_option("--solvers", flags->solvers, "solvers to run")->delimiter(',')->capture_default_str();
  add_solver_options(*cmd, flags->solver_options);
  cmd->callback([flags] { run_quality_bench(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(85, add_bench_quality_command);

}  // namespace agvroute::cli
