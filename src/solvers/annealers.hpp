#pragma once
// The annealing samplers as controller solvers. Each period the problem's QUBO (default
// penalties) is sampled and the lowest-energy sample becomes the plan (the paper's rule);
// an infeasible one is replaced by the greedy plan in the simulator and counted as a fallback.
//
//   sa                 forward simulated annealing on the QUBO (samplers/sa.hpp)
//   sa-reverse         the same, started cold from the greedy plan (heat to s = 1-r, pause, cool)
//   sa-onehot          re-route moves, forward (samplers/onehot.hpp)
//   sa-onehot-reverse  re-route moves from the greedy plan
//   sqa-forward        simulated QA, schedule [[0,0],[20,1]] (samplers/sqa.hpp)
//   sqa-reverse        simulated QA from the greedy plan, the paper's reverse schedule
//                      (r = --reversal-distance, pause --pause-us), one problem per conflict
//                      component (samplers/components.hpp); the plan joins the components' bests
//   sqa-reverse-greedy-paper  the same from the paper's greedy plan (solvers/greedy_paper.hpp)
//
// How to call without the Solver interface (for experiments):
//   AnnealerRun run = run_annealer("sqa-reverse", problem, options, seed);
//   run.samples (SampleSet), run.initial_state (the greedy plan's 0/1 vector for reverse modes),
//   run.plan (what the controller executes)
//   AnnealerSubmission whole;  run_annealer("sqa-reverse", problem, options, seed, whole);  // the paper's way
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "samplers/sample_set.hpp"
#include "solvers/solver.hpp"

namespace agvroute {

struct AnnealerRun {
  SampleSet samples;
  std::optional<std::vector<std::uint8_t>> initial_state;
  // The plan (0/1 per variable): the lowest sample, or with by_components every component's
  // lowest sample joined (samplers/components.hpp), which may be better than every read.
  std::vector<std::uint8_t> plan;
  double plan_energy = 0;  // its energy on the whole problem's QUBO
};

// How a period is put to the sampler (flags --submission and --postprocess, via
// SolverOptions). docs/samplers.md gives the measurements behind the defaults.
struct AnnealerSubmission {
  bool by_components = false;   // one problem per conflict component (samplers/components.hpp)
  bool relative_costs = false;  // with by_components: costs relative to each AGV's cheapest route
  bool presolve = false;        // with by_components: dominated routes dropped first (routing/dominated_routes.hpp)
  // Post-processing, not emulation: every read gets a one-hot descent (samplers/polish.hpp).
  bool polish = false;
};
// By components where the registry says so (sa-onehot, sqa-reverse), else the whole problem;
// by components with the presolve where it says so (sa-onehot, sqa-reverse).
AnnealerSubmission default_submission(const std::string& name);
// The default, overridden by options.submission and options.postprocess; InputError on a bad one.
AnnealerSubmission submission_for(const std::string& name, const SolverOptions& options);
std::string describe(const AnnealerSubmission& submission);  // e.g. "by components, + one-hot descent"

std::vector<std::string> annealer_names();
bool is_annealer(const std::string& name);
bool is_reverse_annealer(const std::string& name);
// InputError naming the flag when `options` cannot run `name` (bad schedule, too many
// sweeps, chained reads by components, ...): make_annealer checks this, before any work.
void check_annealer_options(const std::string& name, const SolverOptions& options,
                            const AnnealerSubmission& submission);
// `options.reads`, threads, reversal_distance, pause_us, sweeps, sweeps_per_us, trotter_slices,
// temperature_mk, reinitialize_state and anneal_schedule are used; InputError on bad ones.
AnnealerRun run_annealer(const std::string& name, const RoutingProblem& problem, const SolverOptions& options,
                         std::uint64_t seed, const AnnealerSubmission& submission);
inline AnnealerRun run_annealer(const std::string& name, const RoutingProblem& problem, const SolverOptions& options,
                                std::uint64_t seed) {
  return run_annealer(name, problem, options, seed, submission_for(name, options));
}
// The annealer of a registry entry (solvers/solver.hpp), given a period as submission_for says.
std::unique_ptr<Solver> make_annealer(const SolverInfo& info, const SolverOptions& options);

}  // namespace agvroute
