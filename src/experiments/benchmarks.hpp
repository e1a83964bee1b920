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

// How each controller degrades under faults (control/faults.hpp): per plant and controller, a
// fault-free run, runs at each per-step delay probability and runs at breakdown rates chosen so
// that on average `agvs_down` AGVs are down at once. Writes a markdown table to `out` and, if
// `csv` is not empty, one CSV line per run.
struct FaultsBenchConfig {
  std::vector<std::pair<std::string, Plant>> plants;
  std::vector<std::string> controllers = {"greedy", "exact", "sa-onehot", "sqa-reverse", "pibt"};
  std::vector<double> delay_probs = {0.01, 0.05, 0.10, 0.20};
  std::vector<double> agvs_down = {1, 3};
  SimulationConfig simulation;  // faults are set per run; breakdown durations from here
  SolverOptions solver_options;
  std::string csv;
};
void run_faults_bench(const FaultsBenchConfig& config, std::FILE* out);

}  // namespace agvroute::experiments
