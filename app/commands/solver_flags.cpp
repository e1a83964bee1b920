#include <algorithm>
#include <fmt/format.h>

#include "commands.hpp"
#include "solvers/reverse_start.hpp"
#include "util/errors.hpp"
#include "commands/flag_checks.hpp"

namespace agvroute::cli {

void add_solver_options(CLI::App& command, SolverOptions& o) {
  command.add_option("--time-limit", o.time_limit_s, fmt::format("exact: time limit per period (s, at most {:g})", kMaxTimeLimitS))
      ->capture_default_str()->check(finite_number(0, kMaxTimeLimitS, true));
  command.add_option("--reads", o.reads, fmt::format("annealers: reads (num_reads) per problem, 1 to {}", kMaxReads))
      ->capture_default_str()->check(whole_number(1, kMaxReads));
  command.add_option("--threads", o.threads,
                     fmt::format("annealers, exact: threads, 1 to {}; results do not depend on it", kMaxThreads))
      ->capture_default_str()->check(whole_number(1, kMaxThreads));
  command.add_option("--reversal-distance", o.reversal_distance, "reverse annealing: r in [0, 1], s goes 1 -> 1-r -> 1")
      ->capture_default_str()->check(finite_number(0, 1));
  command.add_option("--pause-us", o.pause_us,
                     fmt::format("reverse annealing: pause at s = 1-r (microseconds, 0 to {:g})", kMaxAnnealUs))
      ->capture_default_str()->check(finite_number(0, kMaxAnnealUs));
  command.add_option("--sweeps-per-us", o.sweeps_per_us,
                     fmt::format("sqa: Monte-Carlo sweeps per schedule microsecond (0 = default, at most {:g}; "
                                 "at most {} sweeps per read in all)",
                                 kMaxSweepsPerUs, kMaxSweeps))
      ->capture_default_str()->check(finite_number(0, kMaxSweepsPerUs));
  command.add_option("--temperature-mk", o.temperature_mk, "sqa: physical temperature (mK, at most 1000)")
      ->capture_default_str()->check(finite_number(0, 1000, true));
  command.add_option("--trotter", o.trotter_slices, fmt::format("sqa: Trotter slices P (0 = default, at most {})", kMaxTrotter))
      ->capture_default_str()->check(whole_number(0, kMaxTrotter));
  command.add_option("--worldline-kappa", o.worldline_kappa,
                     "sqa: kappa of the fitted freeze-out model, worldline moves attempted at "
                     "min(1, kappa (beta A(s)/2)^2); 0 = local moves only, as OpenJij (at most 1e12)")
      ->capture_default_str()->check(finite_number(0, 1e12));
  command.add_option("--sweeps", o.sweeps, fmt::format("sa, sa-onehot: sweeps per read (0 = default, at most {})", kMaxSweeps))
      ->capture_default_str()->check(whole_number(0, kMaxSweeps));
  command.add_option("--anneal-schedule", o.anneal_schedule,
                     "annealers: schedule as JSON [[t_us, s], ...] (default: [[0,0],[20,1]] forward, the paper's reverse)");
  command.add_option("--submission", o.submission,
                     "annealers: whole (the whole problem, as the paper), components (one problem per conflict "
                     "component) or components-relative (and costs relative to each AGV's cheapest route); "
                     "default: components for sa-onehot and sqa-reverse, whole for the others")
      ->check(CLI::IsMember({"whole", "components", "components-relative"}));
  command.add_option("--presolve", o.presolve,
                     "exact, annealers by components: true drops every route another route of the same AGV beats in "
                     "cost and conflicts before solving, which keeps the optimum; false keeps them; default: true for "
                     "exact, sa-onehot and sqa-reverse, false for the others")
      ->check(CLI::IsMember({"true", "false"}));
  command.add_flag("--postprocess", o.postprocess,
                   "annealers: post-process every read with a one-hot descent (classical, not part of the emulation)");
  command.add_option("--penalties", o.penalties,
                     "annealers: QUBO penalty weights, tight (per conflict component, a = 2b = U + 1; docs/formulation.md) or "
                     "legacy (one pair for the whole problem, as before)")
      ->capture_default_str()->check(CLI::IsMember({"tight", "legacy"}));
  command.add_option("--reverse-start", o.reverse_start,
                     "reverse annealers: start from greedy, greedy-paper, forward-best (sqa-forward's lowest read), "
                     "mean-field, tap or sa-onehot (the samplers with --reads reads); default: the solver's own "
                     "(greedy; greedy-paper for sqa-reverse-greedy-paper)")
      ->check(CLI::IsMember(reverse_start_names()));
  command.add_flag("!--no-reinitialize-state", o.reinitialize_state,
                   "reverse annealers: each read starts from the previous read's final state");
}

// The flags add_solver_options adds.
const std::vector<std::string>& solver_flag_names() {
  static const std::vector<std::string> names = {
      "--time-limit", "--reads", "--threads", "--reversal-distance", "--pause-us", "--sweeps-per-us", "--temperature-mk",
      "--trotter", "--worldline-kappa", "--sweeps", "--anneal-schedule", "--submission", "--presolve", "--postprocess", "--penalties",
      "--no-reinitialize-state", "--reverse-start"};
  return names;
}

void check_solver_flags(const CLI::App& command, const std::string& solver) {
  // The registry says which flags a solver reads; a controller outside it (pibt) reads none.
  const std::vector<std::string> names = solver_names();
  const bool registered = std::find(names.begin(), names.end(), solver) != names.end();
  const std::vector<std::string> used = registered ? solver_info(solver).options : std::vector<std::string>{};
  for (const std::string& flag : solver_flag_names()) {
    if (command.count(flag) == 0 || std::find(used.begin(), used.end(), flag) != used.end()) continue;
    std::string list;
    for (const std::string& f : used) list += (list.empty() ? "" : ", ") + f;
    fail_input(flag, fmt::format("is not used by solver {} (it reads {})", solver, list.empty() ? "none of the solver flags" : list));
  }
}

}  // namespace agvroute::cli
