#pragma once
// A SampleSet judged against its routing problem: what `agvroute solve` and
// `agvroute evaluate` print, and what the experiments tabulate.
//
// How to call:
//   double e_min = objective(problem, solve_exact_cbc(problem, 10).assignment);
//   nlohmann::json j = sample_report(problem, set, e_min, &greedy_x);   // or nullptr
// Output: {"num_reads", "feasible_share", "best": {"energy", "feasible", "assignment"},
//          metrics_json(...) fields (p_s, tts99_wall_us, tts99_qpu_us, residual_energy, shares)}
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "routing/problem.hpp"
#include "routing/qubo.hpp"
#include "samplers/metrics.hpp"
#include "samplers/sample_set.hpp"

namespace agvroute {

// InputError "where: ..." when the set's variables do not match the problem's.
void check_matches(const RoutingProblem& problem, const SampleSet& set, const std::string& where);
// What recompute_energies found: the energies a file claims against the instance's QUBO.
struct EnergyCheck {
  int disagreeing_rows = 0;     // rows whose claimed energy is not the instance's (offset aside)
  bool offset_omitted = false;  // every claimed energy is the instance's minus the QUBO offset,
                                // as sample_qubo(Q, ...) on our dwave-params Q returns them
  double offset = 0;            // the QUBO's offset
  int first_row = -1;           // the first disagreeing row, its claimed and recomputed energy
  double first_claimed = 0, first_recomputed = 0;
};
// Replaces every row's energy with the one the instance's QUBO (penalties `scheme`) gives its
// sample (offset included), so that nothing downstream trusts the file; says what disagreed.
EnergyCheck recompute_energies(const RoutingProblem& problem, SampleSet& set,
                               PenaltyScheme scheme = PenaltyScheme::tight);

// The lowest-energy row whose sample is one route per AGV and collision-free, or the lowest row
// when none is (-1 for an empty set). With tight penalties an infeasible read can lie below a
// feasible one that is not optimal, so a plan is taken from the feasible reads first.
int lowest_feasible_row(const RoutingProblem& problem, const SampleSet& set);
// Reads in the set whose sample is one route per AGV and collision-free.
double feasible_share(const RoutingProblem& problem, const SampleSet& set);
nlohmann::json sample_report(const RoutingProblem& problem, const SampleSet& set, double e_min,
                             const std::vector<std::uint8_t>* initial_state);

}  // namespace agvroute
