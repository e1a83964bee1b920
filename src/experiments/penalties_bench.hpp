#pragma once
// `agvroute bench penalties`: the legacy and the tight QUBO penalties (routing/qubo.hpp) side by
// side on the same conflict components, those of the periods `bench quality` records (a 20-AGV
// default-plant run under the greedy controller). Per scheme, over the multi-AGV components:
//  - the one-hot weight a, the largest |J| of the unscaled Ising model and D-Wave's auto-scale
//    factor (samplers/sqa.hpp), and what 1 unit of cost (1 m) becomes after scaling, in k_B T at
//    s = 0.99: beta B(0.99) / 2 / factor;
//  - the thermal ground-state probability at s = 0.99: the Boltzmann distribution over all 2^n
//    states of the component's classical problem Hamiltonian as the sampler sees it,
//    B(s)/2 (sum h s + sum J s s) / factor at beta = h / (k_B T), enumerated on the components of
//    at most `thermal_max_vars` variables; the probability of the states at the optimum's energy;
//  - the sampler's ground share: `sampler` (default sqa-reverse, with the solver flags) run on
//    each component as its own problem, the share of reads at the component's optimum.
#include <cstdint>
#include <cstdio>
#include <string>

#include "control/simulator.hpp"
#include "solvers/solver.hpp"

namespace agvroute::experiments {

struct PenaltiesBenchConfig {
  SimulationConfig simulation;  // the recorded run
  std::uint64_t solve_seed = 1;
  SolverOptions solver_options;
  std::string sampler = "sqa-reverse";
  int thermal_max_vars = 18;
};
void run_penalties_bench(const PenaltiesBenchConfig& config, std::FILE* out);

}  // namespace agvroute::experiments
