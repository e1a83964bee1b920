#pragma once
// Where a reverse anneal starts. Haba, Ohzeki & Tanaka (Sci. Rep. 2022) start it from the greedy
// plan and name, in their Discussion, the other initial solvers worth trying: forward
// annealing's best read, mean-field approximations and classical samplers. Every reverse
// annealer (solvers/annealers.hpp) starts from its registry entry's start unless
// SolverOptions::reverse_start (`--reverse-start`) names another:
//   greedy, greedy-paper   the heuristics' plans (solvers/greedy.hpp, solvers/greedy_paper.hpp)
//   forward-best           the lowest feasible read of sqa-forward, whole problem (the lowest
//                          read when none is feasible: then it need not be one route per AGV)
//   mean-field, tap        naive / TAP mean field (samplers/mean_field.hpp), rounded per AGV
//                          to its route of largest magnetisation
//   sa-onehot              the lowest feasible read of sa-onehot, whole problem
// The samplers behind a start take `start_reads` reads and the options' penalties; their seed
// is the caller's, so a start is reproducible and the same for any thread count.
//
//   std::vector<std::uint8_t> x = reverse_start_state("tap", problem, qubo, options, 20, seed);
#include <cstdint>
#include <string>
#include <vector>

#include "routing/qubo.hpp"
#include "solvers/solver.hpp"

namespace agvroute {

const std::vector<std::string>& reverse_start_names();
// InputError naming `flag` unless `start` is one of reverse_start_names().
void check_reverse_start(const std::string& start, const std::string& flag);
// Magnetisations -> one route per AGV: each AGV's route of largest m.
std::vector<std::uint8_t> round_per_agv(const RoutingProblem& problem, const std::vector<double>& magnetization);
// The start's state as 0/1 per variable: one route per AGV, except forward-best (see above).
std::vector<std::uint8_t> reverse_start_state(const std::string& start, const RoutingProblem& problem, const Qubo& qubo,
                                              const SolverOptions& options, int start_reads, std::uint64_t seed);

}  // namespace agvroute
