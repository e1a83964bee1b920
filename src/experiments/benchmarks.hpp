#pragma once
// Benchmarks that print a markdown table (`agvroute bench ...`), with a progress bar per run.
//   deadlock: each controller with the deadlock-aware objective and with the paper's plain one,
//             same plant, tasks and seed, one row each (docs/deadlocks.md)
//   robustness: every solver over generated plants, the repo's plants and maps, against PIBT
//   lifelong: goals reached in a number of steps against a reference planner's (RHCR-PBS on kiva)
//   quality:  the share of non-trivial periods of a recorded greedy run where each solver's
//             plan is the exact optimum, and the time per period (docs/samplers.md)
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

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

// Robustness: every solver on generated plants of every family (plant/generate.hpp, two sizes
// x `seeds` seeds each), the repo's plants and imported maps, with a light and a heavy fleet
// (6 % and 14 % of the nodes), each run against PIBT on the same plant, fleet and tasks.
// Prints per solver: runs, runs with a stall > stall_bound periods, unresolved deadlocks,
// tasks against PIBT's, collisions; then the stalled runs per plant family.
struct RobustnessPlant {
  std::string name, family;  // family: a generator family, "repo" or "map"
  Plant plant;
  std::vector<int> fleets;   // AGVs per run
  // 0: the runs take the benchmark's task seed; k > 0: its k-th derived stream
  // (util/rng.hpp's derive_seed). A family whose layout the seed does not draw (kiva) gets
  // k = seed - 1, so that each of its seeds is a run of its own (other tasks and start nodes)
  // rather than the first seed's run repeated, and its first seed's runs stay as they were.
  std::uint64_t task_stream = 0;
};
// Generated plants + the repo's; with `families` only the plants of those families ("repo": the
// repo's plants), which the caller has checked are names of plant_families() or "repo".
std::vector<RobustnessPlant> robustness_plants(int seeds, bool quick, const std::vector<std::string>& families = {});
RobustnessPlant robustness_map(const std::string& name, Plant plant, bool quick);
struct RobustnessBenchConfig {
  std::vector<RobustnessPlant> plants;
  std::vector<std::string> solvers;  // empty: greedy, exact, sa-onehot, sqa-reverse, pibt
  SimulationConfig simulation;       // agvs is set per run
  SolverOptions solver_options;
  int stall_bound = 10;
  std::string runs_csv;  // one row per run here, when not empty
};
void run_robustness_bench(const RobustnessBenchConfig& config, std::FILE* out);

// How each controller degrades under faults (control/faults.hpp): per plant and controller, a
// fault-free run, runs at each per-step delay probability and runs at breakdown rates chosen so
// that on average `agvs_down` AGVs are down at once, and runs with one AGV broken down for
// `one_down_periods` periods (each of `one_down` (step, AGV) cases; the issue's "rest of the fleet
// keeps moving" figure, docs/faults.md). Writes a markdown table to `out` and, if
// `csv` is not empty, one CSV line per run.
struct FaultsBenchConfig {
  std::vector<std::pair<std::string, Plant>> plants;
  std::vector<std::string> controllers = {"greedy", "exact", "sa-onehot", "sqa-reverse", "pibt"};
  std::vector<double> delay_probs = {0.01, 0.05, 0.10, 0.20};
  std::vector<double> agvs_down = {1, 3};
  std::vector<std::pair<int, int>> one_down = {{30, 0}, {450, 3}, {900, 9}};  // (step, AGV)
  int one_down_periods = 100;  // 0: no such runs
  SimulationConfig simulation;  // faults are set per run; breakdown durations from here
  SolverOptions solver_options;
  std::string csv;
};
void run_faults_bench(const FaultsBenchConfig& config, std::FILE* out);

// Exact solver against the CBC (`cbc`) and GLPK (`glpsol`) command lines: for each fleet size a
// greedy run of warmup + periods periods on `plant`; each of the last `periods` periods is
// written as an LP file (io: to_lp, as `simulate --dump-problems` writes them) and solved by
// ours and by each command line, with the same time limit. Prints per fleet size the times, how
// many each proved, optimum agreement and our time over each one's, measured in the same run.
struct ExactBenchConfig {
  Plant plant;
  std::string plant_name;
  std::vector<int> fleets = {20, 100, 400, 1000};
  int warmup = 5;
  int periods = 3;
  double time_limit_s = 60;
  int threads = 1;
  bool presolve = true;
  std::filesystem::path dump_dir;  // keep the LP and JSON files here (empty: a temporary file each)
  SimulationConfig simulation;     // seed, candidates, objective (agvs and iterations set per fleet)
};
void run_exact_bench(const ExactBenchConfig& config, std::FILE* out);

// Lifelong throughput against a reference planner (docs/bench/lifelong.md): each solver runs the
// fleet for `steps` steps (periods of H steps, the last one cut at `steps`) on `plant`, and the
// goals reached are counted as RHCR counts them (Li et al., "Lifelong Multi-Agent Path Finding
// in Large-Scale Warehouses", AAAI 2021): an agvroute task is two goals, its pick-up and its
// drop-off, each counted when reached within the steps. The reference rows ({"agvs", "goals"})
// come from a file; the table gives goals over the reference's, the steps per goal over the
// shortest distance (how much of the travel is detour or waiting), the working rate and the
// longest stall.
struct LifelongStats {
  int goals = 0;            // pick-ups and drop-offs reached within the steps
  int tasks = 0;            // drop-offs reached within the steps
  double detour = 0;        // steps taken over shortest distance, summed over the goals reached
};
// The goals of a run (its positions and events) within its first `steps` steps.
LifelongStats lifelong_stats(const Plant& plant, const DistanceTable& distances, const SimulationResult& run, int steps);

struct LifelongBenchConfig {
  Plant plant;
  std::string plant_name;
  std::vector<std::string> solvers = {"exact", "sa-onehot", "greedy", "pibt"};
  std::vector<int> fleets = {20, 60, 100, 200, 400};
  int steps = 500;
  int seeds = 1;  // runs per solver and fleet: seeds simulation.seed, +1, ...; the table gives their means
  int stall_bound = 10;
  // {"name", "source", "steps", "rows": [{"agvs", "goals", "by_seed"}]}, or null. "by_seed" (optional):
  // the reference's goals for its seeds 1, 2, ...; with seeds > 1 the ratio is our mean over
  // its mean over as many of its seeds (its seeds are its own draws, not ours: only the means
  // compare), else over "goals".
  nlohmann::json reference;
  SimulationConfig simulation;  // seed, candidates, traffic; agvs and iterations are set per run
  SolverOptions solver_options;
};
void run_lifelong_bench(const LifelongBenchConfig& config, std::FILE* out);

}  // namespace agvroute::experiments
