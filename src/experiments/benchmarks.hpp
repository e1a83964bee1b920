#pragma once
// Benchmarks that print a markdown table (`agvroute bench ...`), with a progress bar per run.
//   deadlock: each controller with the deadlock-aware objective and with the paper's plain one,
//             same plant, tasks and seed, one row each (docs/deadlocks.md)
//   quality:  the share of non-trivial periods of a recorded greedy run where each solver's
//             plan is the exact optimum, and the time per period (docs/samplers.md)
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "solvers/solver.hpp"

namespace agvroute::experiments {

struct DeadlockBenchConfig {
  std::vector<std::pair<std::string, Plant>> plants;  // name, plant
  std::vector<std::string> controllers;               // empty: exact, greedy, sa-onehot, pibt
  SimulationConfig simulation;
  SolverOptions solver_options;
};
void run_deadlock_bench(const DeadlockBenchConfig& config, std::FILE* out);

// It records every period's problem of a default-plant run under the greedy controller, keeps
// the non-trivial periods (some claim is shared by routes of two or more AGVs, so the QUBO has
// a conflict penalty and greedy's plan can be suboptimal), computes each one's exact optimum
// E_min with CBC and runs each solver on them as the controller would (Solver::solve, one seed
// per period). A period counts as solved when the plan is feasible and its objective is
// E_min; the time is the wall time of the solve call.
struct QualityBenchConfig {
  SimulationConfig simulation;  // the recorded run
  std::uint64_t solve_seed = 1;
  SolverOptions solver_options;
  std::vector<std::string> solvers = {"sa-onehot", "sqa-reverse"};
};
void run_quality_bench(const QualityBenchConfig& config, std::FILE* out);

}  // namespace agvroute::experiments
