#pragma once
// The one interface every solver offers the controller. A solver sees only the period's
// RoutingProblem (groups, costs, claim rows) — never the plant.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "routing/problem.hpp"

namespace agvroute {

// Everything a solver may be configured with from the command line. Fields a solver does
// not use are ignored by it.
struct SolverOptions {
  double time_limit_s = 10;  // exact: per-period limit
  // Annealing samplers (D-Wave Ocean vocabulary).
  int reads = 1000;                // num_reads
  int threads = 1;                 // reads are split over threads; results do not depend on it
  double reversal_distance = 0.45; // reverse anneal: s goes 1 -> 1 - r -> 1
  double pause_us = 10;            // reverse anneal: pause at s = 1 - r
  double sweeps_per_us = 0;        // sqa: Monte-Carlo sweeps per schedule microsecond (0 = default)
  double temperature_mk = 12;      // sqa: physical temperature
  int trotter_slices = 0;          // sqa: P (0 = default)
  double worldline_kappa = 1;      // sqa: worldline moves at min(1, kappa (beta A/2)^2); 0 = local moves only
  int sweeps = 0;                  // sa / sa-onehot: sweeps per read (0 = default)
  bool reinitialize_state = true;  // reverse anneal: every read starts from the initial state
  // Reverse annealers: where the anneal starts (solvers/reverse_start.hpp); "" = the registry's.
  std::string reverse_start;
  std::string anneal_schedule;     // [[t_us, s], ...] as JSON text; empty = the mode's default
  // How an annealer is given a period (solvers/annealers.hpp): "" = the solver's own way,
  // "whole", "components" or "components-relative".
  std::string submission;
  // Drop dominated routes first (routing/dominated_routes.hpp): "" = the solver's own (exact and
  // the annealers by components by default: yes), "true" or "false". Annealers only by components.
  std::string presolve;
  bool postprocess = false;        // annealers: one-hot descent of every read (classical, not emulation)
  std::string penalties = "tight"; // annealers: QUBO penalty weights, "tight" or "legacy" (routing/qubo.hpp)
};

struct SampleSet;  // samplers/sample_set.hpp

struct SolveOutcome {
  Assignment assignment;        // route index per AGV
  bool proven_optimal = false;  // the solver proved no better plan exists
  bool hit_limit = false;       // a time limit stopped it; assignment is its best incumbent
  double gap = 0;               // exact: (objective - proven bound) / max(1, |objective|) when hit_limit
  std::string note;             // anything the user should know (e.g. "time limit: incumbent used")
  double energy = 0;            // QUBO energy of the assignment, where the solver computed one
  std::shared_ptr<const SampleSet> samples;  // annealers: every read of this call
  std::shared_ptr<const std::vector<std::uint8_t>> initial_state;  // reverse annealers: the start (0/1)
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  // `seed` is given per call (per period) so that stochastic solvers are reproducible.
  virtual SolveOutcome solve(const RoutingProblem& problem, std::uint64_t seed) = 0;
};

// What a solver is, declared once in the registry (solvers/registry.cpp) so that no code has
// to tell it from its name.
enum class SolverKind { heuristic, exact, annealer };
enum class SamplerKind { none, sa, sa_onehot, sqa };
struct SolverInfo {
  std::string name;
  SolverKind kind = SolverKind::heuristic;
  SamplerKind sampler = SamplerKind::none;  // annealers: the sampler (samplers/)
  bool reverse = false;        // annealers: reverse annealing, started from `start`'s plan
  bool by_components = false;  // annealers: one problem per conflict component unless told otherwise
  std::vector<std::string> options;  // the command-line flags of SolverOptions it reads
  std::string start = "greedy";      // reverse annealers: the heuristic whose plan they start from
  bool presolve = false;       // annealers by components: dominated routes dropped first unless told otherwise
  // Timed routes its periods get unless --max-waits says otherwise (CandidateOptions::max_waits,
  // routing/wait_variants.hpp): the waits put into every candidate route. 1 where measured to
  // help (exact, sa-onehot: docs/deadlocks.md, "Timed routes"), else 0.
  int max_waits = 0;
  bool yields_samples() const { return kind == SolverKind::annealer; }
};

// The registry: every solver, in a fixed order (heuristics, exact, annealers).
const std::vector<SolverInfo>& solver_registry();
// A solver's entry; throws InputError naming --solver for an unknown name.
const SolverInfo& solver_info(const std::string& name);
// Creates a solver by name; throws InputError naming the flag for an unknown name.
std::unique_ptr<Solver> make_solver(const std::string& name, const SolverOptions& options);
std::vector<std::string> solver_names();  // sorted

}  // namespace agvroute
