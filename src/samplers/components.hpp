#pragma once
// Sampling a period's problem one conflict component at a time (the decomposition of the
// exact solver, solvers/exact.hpp, applied to the samplers). AGVs that share no claim with
// another AGV are independent, so the joint optimum is the union of the components' optima:
//  - an AGV alone in its component takes its cheapest route (with an initial state: its
//    initial route if that is one of the cheapest), no sampling needed;
//  - every component of two or more AGVs becomes its own QUBO (the penalties of that
//    component alone, routing/qubo.hpp; with the tight scheme these are the weights it has in
//    the whole problem's QUBO too) and is sampled with its own num_reads reads and seed
//    derive_seed(seed, c), c = 0, 1, ... over the sampled components in AGV order. On a QPU
//    this is one problem per component, each auto-scaled on its own, so a component's cost
//    differences are measured against its own penalty scale rather than the largest one.
//  - presolve (optional): dominated routes are dropped first (routing/dominated_routes.hpp),
//    and the components are those of the routes left, so they are smaller and fewer; the
//    dropped routes are 0 in every read, and an initial route that was dropped starts on the
//    route it was dropped for. The optimum of the whole problem is unchanged.
//  - relative_costs (optional): each AGV's costs are taken relative to its cheapest route
//    (d* - low_i, the constant sum_i low_i goes into the offset). Feasible energies are
//    unchanged; with the legacy penalties the one-hot penalty a then no longer has to outweigh
//    the absolute distance max stay_i, so a and b shrink to about the cost spread (the tight
//    penalties use relative costs already).
//
// The SampleSet of the whole problem: read k is the union of read k of every component (and
// the singletons' routes), with energies recomputed on the whole problem's QUBO (the one the
// caller passes), so p_s is the share of reads in which every component is at its optimum.
// `best` joins every component's own lowest-energy feasible sample (its lowest sample if none is
// feasible, samplers/report.hpp lowest_feasible_row): the plan, at least as good as any feasible
// read. Timing: total_wall_us sums the components' sampling times; the QPU-equivalent anneal
// time per read is one schedule (the components anneal side by side, as in a parallel
// embedding). Identical for any thread count if the component sampler is.
//
// How to call:
//   ComponentSampling run = sample_by_components(problem, build_qubo(problem), 100, greedy_x, seed, false,
//       [&](const ProblemComponent&, const Qubo& qubo, const std::optional<std::vector<std::uint8_t>>& initial,
//           std::uint64_t seed, int threads) {
//         SqaRequest request;  request.num_reads = 100;  request.seed = seed;  ...
//         return sample_sqa(qubo, request);
//       });
//   run.samples (100 rows), run.best (0/1 per variable of the whole problem)
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "routing/problem.hpp"
#include "routing/qubo.hpp"
#include "samplers/sample_set.hpp"

namespace agvroute {

struct ProblemComponent {
  RoutingProblem problem;      // the component's AGVs only, in order; their (live) routes in the whole problem's order
  std::vector<int> agvs;       // component AGV -> AGV of the whole problem
  std::vector<int> variables;  // component variable -> variable of the whole problem
  double cost_shift = 0;       // with relative_costs: sum of the AGVs' cheapest costs, else 0
};

// The components of two or more AGVs, in the order of conflict_components(). With `alive` (one
// flag per variable) only the live routes are kept and the components are live_components().
std::vector<ProblemComponent> multi_agv_components(const RoutingProblem& problem, bool relative_costs,
                                                   const std::vector<char>* alive = nullptr);
// The QUBO a component is sampled on: the component's penalties under `scheme`, the cost shift
// in the offset, so that a feasible energy is the component's objective.
Qubo component_qubo(const ProblemComponent& component, PenaltyScheme scheme = PenaltyScheme::tight);

// (the component, its QUBO, its part of the initial state, its seed, the threads it may use)
// -> its SampleSet.
using ComponentSampler = std::function<SampleSet(const ProblemComponent& component, const Qubo& qubo,
                                                 const std::optional<std::vector<std::uint8_t>>& initial,
                                                 std::uint64_t seed, int threads)>;

struct ComponentSampling {
  SampleSet samples;
  std::vector<std::uint8_t> best;
};

// `sampler` must return num_reads rows, one per read (answer_mode raw), each a 0/1 sample of
// the QUBO it is given. `initial`: 0/1 per variable of the whole problem, or nothing.
// `threads`: with at least that many components they are sampled side by side, one thread
// each; otherwise one after the other, each with all the threads. The result is the same.
ComponentSampling sample_by_components(const RoutingProblem& problem, const Qubo& whole_qubo, int num_reads,
                                       const std::optional<std::vector<std::uint8_t>>& initial, std::uint64_t seed,
                                       bool relative_costs, const ComponentSampler& sampler, int threads = 1,
                                       PenaltyScheme scheme = PenaltyScheme::tight, bool presolve = false);

}  // namespace agvroute
