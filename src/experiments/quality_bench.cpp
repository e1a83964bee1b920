#include <algorithm>
#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "experiments/benchmarks.hpp"
#include "samplers/metrics.hpp"
#include "routing/qubo.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "util/progress.hpp"
#include "util/rng.hpp"
#include "util/statistics.hpp"

namespace agvroute::experiments {

namespace {

struct Period {
  RoutingProblem problem;
  double e_min = 0;
};

bool has_conflict(const RoutingProblem& problem) {
  return std::any_of(problem.claim_rows.begin(), problem.claim_rows.end(),
                     [&](const std::vector<int>& row) { return problem.spans_agvs(row); });
}

// The flags that change what an annealer does, for the table's settings column.
std::string settings_text(const std::string& solver, const SolverOptions& o) {
  const SolverInfo& info = solver_info(solver);
  if (info.kind == SolverKind::heuristic) return "-";
  if (info.kind == SolverKind::exact) return fmt::format("time limit {} s", o.time_limit_s);
  std::string text = fmt::format("{} reads", o.reads);
  if (info.sampler == SamplerKind::sqa) {
    text += fmt::format(", {} sweeps/us, P = {}, {} mK", o.sweeps_per_us > 0 ? fmt::format("{}", o.sweeps_per_us) : "default",
                        o.trotter_slices > 0 ? fmt::format("{}", o.trotter_slices) : "default", o.temperature_mk);
    if (o.worldline_kappa != 1) text += fmt::format(", kappa {}", o.worldline_kappa);
  } else {
    text += fmt::format(", {} sweeps", o.sweeps > 0 ? fmt::format("{}", o.sweeps) : "default");
  }
  if (info.reverse) text += fmt::format(", r = {}, pause {} us", o.reversal_distance, o.pause_us);
  if (!o.anneal_schedule.empty()) text += ", schedule " + o.anneal_schedule;
  if (o.threads > 1) text += fmt::format(", {} threads", o.threads);
  return text;
}

}  // namespace

void run_quality_bench(const QualityBenchConfig& flags, std::FILE* out) {
  std::vector<std::unique_ptr<Solver>> solvers;
  std::vector<std::string> settings;
  for (const auto& name : flags.solvers) {
    solvers.push_back(make_solver(name, flags.solver_options));
    std::string text = settings_text(name, flags.solver_options);
    if (solver_info(name).kind == SolverKind::annealer) text += ", " + describe(submission_for(name, flags.solver_options));
    settings.push_back(std::move(text));
  }

  std::vector<Period> periods;
  {
    const std::vector<RoutingProblem> recorded = record_greedy_problems(Plant::default_plant(), flags.simulation);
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
    fmt::print(out, "default plant, {} AGVs, {} periods of {} steps, seed {}: {} non-trivial periods "
               "(a claim shared by two or more AGVs), solve seed {}\n\n",
               flags.simulation.agvs, flags.simulation.iterations, flags.simulation.candidates.horizon, flags.simulation.seed,
               periods.size(), flags.solve_seed);
  }

  // Reverse annealers also get where their reads end on the periods whose start is not optimal,
  // the only ones where the anneal has something to find: same (the start), ground (an
  // optimum), other; shares of those periods' reads (samplers/metrics.hpp).
  fmt::print(out, "| solver | settings | periods | optimum share | mean ms / period | p99 ms / period | "
                  "start not optimal | optimum share there | reads same / ground / other there |\n");
  fmt::print(out, "|---|---|---:|---:|---:|---:|---:|---:|---|\n");
  for (std::size_t s = 0; s < solvers.size(); ++s) {
    ProgressBar bar(flags.solvers[s], static_cast<int>(periods.size()));
    std::vector<double> ms;
    int hits = 0, hard = 0, hard_hits = 0;
    double same = 0, ground = 0, other = 0;  // reads on the hard periods, summed shares
    for (std::size_t p = 0; p < periods.size(); ++p) {
      const auto started = std::chrono::steady_clock::now();
      const SolveOutcome outcome = solvers[s]->solve(periods[p].problem, derive_seed(flags.solve_seed, p));
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
      const RoutingProblem& problem = periods[p].problem;
      const bool hit = is_valid_assignment(problem, outcome.assignment) && is_feasible(problem, outcome.assignment) &&
                       is_at_energy(objective(problem, outcome.assignment), periods[p].e_min);
      hits += hit;
      if (outcome.initial_state && outcome.samples) {
        const Assignment start = from_variables(problem, *outcome.initial_state);
        if (!is_at_energy(objective(problem, start), periods[p].e_min)) {
          ++hard;
          hard_hits += hit;
          const SampleMetrics m = compute_metrics(*outcome.samples, periods[p].e_min, outcome.initial_state.get());
          if (m.shares) same += m.shares->same, ground += m.shares->ground, other += m.shares->other;
        }
      }
      bar.update(static_cast<int>(p + 1), fmt::format("{} at optimum", hits));
    }
    bar.finish();
    double mean = 0;
    for (double t : ms) mean += t;
    if (!ms.empty()) mean /= static_cast<double>(ms.size());
    const double share = periods.empty() ? 0 : 100.0 * hits / static_cast<double>(periods.size());
    std::string hard_cells = "— | — | —";
    if (hard > 0)
      hard_cells = fmt::format("{} | {:.1f} % | {:.3f} / {:.3f} / {:.3f}", hard, 100.0 * hard_hits / hard, same / hard,
                               ground / hard, other / hard);
    else if (solver_info(flags.solvers[s]).reverse)
      hard_cells = "0 | — | —";
    fmt::print(out, "| {} | {} | {} | {:.1f} % | {:.1f} | {:.1f} | {} |\n", flags.solvers[s], settings[s], periods.size(),
               share, mean, percentile(ms, 0.99), hard_cells);
    std::fflush(out);
  }
}


}  // namespace agvroute::experiments
